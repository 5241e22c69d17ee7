#!/usr/bin/env bash
# Cross-compiler determinism (issues #14 item 5, #21 item 3): the same scenes run by two builds of wetdem
# (e.g. GCC and Clang) must give the same bits: a random-packing preparation (its snapshot: positions, radii,
# velocities, cell, contacts, dynamics), the fixed-skeleton SWCC on it, and a relaxed suction test on another
# random packing, each with 1 and 2 OpenMP threads.
# Usage: compare_builds.sh WETDEM_A WETDEM_B OUT
# Exit 0: every output equal byte for byte (CSV as written; snapshots as h5dump text at 17 significant digits,
# every dataset and attribute: the HDF5 files themselves carry object times); 1: a difference (the first
# differing lines are printed); 77: skipped (a build is missing, or no h5dump), with the reason.
set -eu
a=$1
b=$2
out=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
for w in "$a" "$b"; do
  if [ ! -x "$w" ]; then
    echo "SKIPPED: no wetdem at $w (build both compilers to compare them)"
    exit 77
  fi
done
command -v h5dump >/dev/null || {
  echo "SKIPPED: h5dump not found (hdf5-tools)"
  exit 77
}
rm -rf "$out"
# One build's outputs: OUT/<label>/<threads>/...
run_all() {
  wetdem=$1
  dir=$2
  for t in 1 2; do
    d=$dir/threads-$t
    mkdir -p "$d"
    # 500 spheres of PSD 1: radius expansion to 10 kPa at 0.5 deg (~60,000 steps), then the fixed-skeleton
    # drying SWCC with the paper's fusion variant (psd-study-small's sample).
    OMP_NUM_THREADS=$t "$wetdem" run "$root/cases/psd-study-small/psd1-n500.toml" --out "$d" --quiet
    # 200 spheres d = 1-2 um, prepared, then relaxed (DEM) at five suctions (stability-extremes-random).
    OMP_NUM_THREADS=$t "$wetdem" run "$root/cases/stability-extremes-random/prepare-d1-2um.toml" --out "$d" --quiet
    cp "$root/cases/stability-extremes-random/d1-2um-relaxed-toroidal.toml" "$d/"
    OMP_NUM_THREADS=$t "$wetdem" run "$d/d1-2um-relaxed-toroidal.toml" --out "$d" --quiet
    for h in "$d"/*.h5; do
      h5dump -m '%.17g' "$h" >"$h.txt"
    done
  done
}
run_all "$a" "$out/a"
run_all "$b" "$out/b"
status=0
n=0
for f in $(cd "$out/a" && find . -name '*.csv' -o -name '*.h5.txt' | sort); do
  n=$((n + 1))
  # The h5dump text names the file it dumped: compare from its first line on without the path.
  if ! diff -q <(sed 1d "$out/a/$f") <(sed 1d "$out/b/$f") >/dev/null 2>&1; then
    echo "DIFFERENT: $f"
    diff <(sed 1d "$out/a/$f") <(sed 1d "$out/b/$f") | head -8
    status=1
  fi
done 2>/dev/null
echo "compare_builds: $n outputs of $a and $b compared: $([ $status -eq 0 ] && echo 'all equal' || echo 'DIFFERENT')"
exit $status

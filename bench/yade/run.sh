#!/usr/bin/env bash
# wetdem vs Yade 2023.02a, side by side on the same packings, tables and thread count (issues 8, 20; README
# "Performance", docs/measurements.md "Yade").
#
#   bench/yade/run.sh [--sizes "30"] [--random N] [--relaxed N] [--relaxed-suction-Pa 2000] [--threads "1"]
#                     [--suctions-Pa 300,1000,10000,100000] [--steps 10] [--relaxed-steps 200] [--no-relax]
#                     [--repeats 3] [--out DIR]
#
# 1. installs Yade (Debian 12 package `yade`) if missing; builds wetdem (build/release);
# 2. the bridge law of both sides: wetdem's table law (`wetdem bridge-table`, default grid, OUT/bridge-table.h5);
#    Yade's M(r=1) ... M(r=10) from that law by `wetdem bridge-yade-tables --law table` (the one writer of
#    Yade's 8-column format; Yade's historical 80 x 350 grid);
# 3. packings (yade_prep): simple cubic n^3 lattices (r = 0.1 mm, touching); optionally a random loose
#    polydisperse packing (--random N, fixed); the relaxed polydisperse packing (--relaxed N: N/8 spheres of
#    diameters 0.1-0.2 mm, beta(1, 1) by mass, radius expansion to 10 kPa at 0.5 deg, seed 1, tiled 2 x 2 x 2
#    as bench/capillary/bench_relaxed_step does; kept in OUT across runs);
# 4. FIXED skeleton, per lattice/random case, thread count and repetition: wetdem (bench_yade_capillary: one
#    capillary update per suction, Google Benchmark), then Yade (yade_capillary.py: the capillary engine's time
#    per step) with, per suction, the NARROWEST detection range that finds wetdem's bridge set: gap / (R1 + R2)
#    up to the largest of wetdem's bridges (bridge_gap_ratio; 0 = contacts only on a lattice), plus 1e-6;
# 5. RELAXED skeleton (the headline), per thread count and repetition: wetdem (bench_dem_packing) and Yade
#    (yade_relaxed.py), the same physics (contact law, damping, dt, fixed cell, capillary at one suction, drying
#    path, fusion F / (1 + m)): ms per DEM step, then one SWCC point: steps and seconds to relax from the
#    file's state to an unbalanced force ratio of 1e-2. Yade's range: the law's largest rupture gap over
#    (R1 + R2) among the packing's radii at that suction (rupture_gap_ratio), plus 1e-6: every pair able to
#    hold a bridge, as particles move;
# 6. prints the side-by-side tables (compare.py), writes OUT/summary.csv and OUT/relaxed.csv, and logs the load
#    (uptime) with every run: the machine is shared, a ratio under load is a lower bound of neither code.
# A benchmark, not a test: nothing here is registered in ctest.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
sizes="30"
random_n=0
relaxed_n=10000
relaxed_suction=2000
threads="1"
suctions="300,1000,10000,100000"
steps=10
relaxed_steps=200
relax=1
repeats=3
out="$root/out/bench-yade"
radius=1e-4

while [[ $# -gt 0 ]]; do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --random) random_n="$2"; shift 2 ;;
    --relaxed) relaxed_n="$2"; shift 2 ;;
    --relaxed-suction-Pa) relaxed_suction="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --suctions-Pa) suctions="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --relaxed-steps) relaxed_steps="$2"; shift 2 ;;
    --no-relax) relax=0; shift ;;
    --repeats) repeats="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,32p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# 1. Yade and wetdem
if ! dpkg-query -W -f='${Status}' yade 2>/dev/null | grep -q "install ok installed"; then
  echo "run.sh: installing Yade (Debian package yade)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y yade
fi
echo "run.sh: $(dpkg-query -W -f='Yade ${Version}' yade); wetdem $(git -C "$root" rev-parse --short HEAD)" \
  "$(git -C "$root" diff --quiet HEAD -- model cli || echo '(model/ or cli/ modified)')"
[[ -f "$root/build/release/build.ninja" ]] || cmake --preset release -S "$root" >/dev/null
cmake --build "$root/build/release" --target wetdem yade_prep bench_yade_capillary bench_dem_packing -j2 >/dev/null
wetdem="$root/build/release/cli/wetdem"
prep="$root/build/release/bench/yade/yade_prep"
bench="$root/build/release/bench/yade/bench_yade_capillary"
steps_bench="$root/build/release/bench/yade/bench_dem_packing"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
load() { echo "load $(cut -d' ' -f1-3 /proc/loadavg)"; }

# 2. the law on both sides
table="$out/bridge-table.h5"
[[ -s "$table" ]] || "$wetdem" bridge-table --out "$table"
tables="$out/tables"
if [[ ! -s "$tables/M(r=10)" ]]; then
  mkdir -p "$tables"
  "$wetdem" bridge-yade-tables --dir "$tables" --law table --table "$table" | tail -1
fi

# 3. packings
cases=()
for n in $sizes; do
  [[ -s "$out/sc$n.txt" ]] || "$prep" lattice --n "$n" --radius "$radius" --out "$out/sc$n.txt"
  cases+=("sc$n")
done
if [[ "$random_n" -gt 0 ]]; then
  [[ -s "$out/random$random_n.txt" ]] || "$prep" random --n "$random_n" --r-min 5e-5 --r-max "$radius" \
    --solid-fraction 0.33 --seed 1 --out "$out/random$random_n.txt"
  cases+=("random$random_n")
fi
if [[ "$relaxed_n" -gt 0 && ! -s "$out/relaxed$relaxed_n.txt" ]]; then
  echo "run.sh: preparing relaxed$relaxed_n (radius expansion, minutes)"
  (( relaxed_n % 8 == 0 )) || { echo "run.sh: --relaxed $relaxed_n: a multiple of 8 (N/8 spheres tiled 2 x 2 x 2)" >&2; exit 2; }
  OMP_NUM_THREADS=1 "$prep" relaxed --n $((relaxed_n / 8)) --r-min 5e-5 --r-max "$radius" --seed 1 --tile 2,2,2 \
    --out "$out/relaxed$relaxed_n.txt"
fi

# 4. fixed skeleton
pairs=()
for c in "${cases[@]}"; do
  for t in $threads; do
    for ((rep = 1; rep <= repeats; ++rep)); do
      y="$out/yade_${c}_t${t}_r$rep.csv" w="$out/wetdem_${c}_t${t}_r$rep.csv"
      echo "run.sh: $c, $t thread(s), repetition $rep: wetdem ($(load))"
      OMP_NUM_THREADS="$t" "$bench" --packing "$out/$c.txt" --suctions "$suctions" --law table \
        --table-file "$table" --variant reduce --path drying --out "$w" --benchmark_min_time=0.5 \
        > "$out/wetdem_${c}_t${t}_r$rep.log" 2>&1 || { echo "run.sh: wetdem failed, see its log" >&2; exit 1; }
      gaps=$(python3 -c "import csv,sys; print(','.join(repr(float(r['bridge_gap_ratio']) * (1 + 1e-6) + 1e-6) \
        for r in csv.DictReader(open(sys.argv[1]))))" "$w")
      echo "run.sh: $c, $t thread(s), repetition $rep: Yade, detection gaps / (R1 + R2) $gaps ($(load))"
      (cd "$out" && OMP_NUM_THREADS="$t" yade -n -x -j "$t" "$here/yade_capillary.py" --packing "$out/$c.txt" \
         --tables "$tables" --suctions "$suctions" --detection-gaps "$gaps" --steps "$steps" --out "$y") \
        > "$out/yade_${c}_t${t}_r$rep.log" 2>&1 || { echo "run.sh: Yade failed, see $out/yade_${c}_t${t}_r$rep.log" >&2; exit 1; }
      grep '^yade:' "$out/yade_${c}_t${t}_r$rep.log" | sed 's/^/run.sh:   /'
      pairs+=("$c#$rep:$y:$w")
    done
  done
done
if [[ ${#pairs[@]} -gt 0 ]]; then
  python3 "$here/compare.py" "${pairs[@]}" --summary "$out/summary.csv"
  echo "run.sh: fixed-skeleton summary in $out/summary.csv ($(load))"
fi

# 5. relaxed skeleton
if [[ "$relaxed_n" -gt 0 ]]; then
  packing="$out/relaxed$relaxed_n.txt"
  relax_flag=(); [[ $relax -eq 1 ]] && relax_flag=(--relax)
  rows=()
  for t in $threads; do
    for ((rep = 1; rep <= repeats; ++rep)); do
      w="$out/wetdem_relaxed${relaxed_n}_t${t}_r$rep.csv" y="$out/yade_relaxed${relaxed_n}_t${t}_r$rep.csv"
      echo "run.sh: relaxed$relaxed_n, $t thread(s), repetition $rep: wetdem ($(load))"
      OMP_NUM_THREADS="$t" "$steps_bench" --packing "$packing" --suction "$relaxed_suction" --law table \
        --table-file "$table" --variant reduce --steps "$relaxed_steps" "${relax_flag[@]}" --out "$w" \
        | sed 's/^/run.sh:   /'
      gap=$(python3 -c "import csv,sys; r = next(csv.DictReader(open(sys.argv[1]))); \
        print(repr(float(r['rupture_gap_ratio']) * (1 + 1e-6) + 1e-6))" "$w")
      echo "run.sh: relaxed$relaxed_n, $t thread(s), repetition $rep: Yade, detection gap / (R1 + R2) $gap ($(load))"
      (cd "$out" && OMP_NUM_THREADS="$t" yade -n -x -j "$t" "$here/yade_relaxed.py" --packing "$packing" \
         --tables "$tables" --suction "$relaxed_suction" --detection-gap "$gap" --steps "$relaxed_steps" \
         "${relax_flag[@]}" --out "$y") > "${y%.csv}.log" 2>&1 \
        || { echo "run.sh: Yade failed, see ${y%.csv}.log" >&2; exit 1; }
      grep '^yade:' "${y%.csv}.log" | sed 's/^/run.sh:   /'
      rows+=("relaxed$relaxed_n#$rep:$y:$w")
    done
  done
  python3 "$here/compare.py" --relaxed "${rows[@]}" --summary "$out/relaxed.csv"
  echo "run.sh: relaxed summary in $out/relaxed.csv ($(load))"
fi

#!/usr/bin/env bash
# Issue #20's five performance figures, measured side by side in one run on this machine and put in one
# table (README "Performance"; each part's own table and where its time goes in docs/measurements.md):
#   1. Yade 2023.02a / wetdem, the relaxed polydisperse 10,000-sphere DEM step (bench/yade/run.sh --relaxed)
#   2. wetdem / LAMMPS gran/hooke/history, dry, 10,000 and 100,000 spheres, 1 thread / rank (bench/lammps)
#   3. the 2-thread speed-up of both, from the same LAMMPS runs
#   4. spatial order at 1,000,000 spheres: shuffled input with the Morton sort against coherent input
#      without it, dry and with bridges (bench_spatial_order, table law at 2 kPa)
#   5. memory per particle at 1,000,000 spheres with bridges: peak resident set (bench_memory 50 100)
#
#   bench/performance.sh [--repeats 3] [--out out/performance] [--skip-1m]
#
# Runs the parts one after the other (about 12 min on an idle 2-core machine; --skip-1m leaves out 4 and 5,
# about 4 min), logs the load with each, and writes OUT/summary.md and OUT/summary.csv
# (bench/performance_summary.py). A benchmark, not a test: nothing here is in ctest. The machine is shared:
# each figure carries the 1-minute load average of its runs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
repeats=3
out="$root/out/performance"
skip_1m=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --repeats) repeats="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --skip-1m) skip_1m=1; shift ;;
    -h|--help) sed -n '2,17p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "performance.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
commit="$(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- model cli bench || echo '+modified')"
echo "performance.sh: wetdem $commit, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%FT%TZ)" |
  tee "$out/run.log"

echo "== 1. Yade, relaxed 10,000 spheres" | tee -a "$out/run.log"
"$here/yade/run.sh" --sizes "" --relaxed 10000 --repeats "$repeats" --out "$out/yade" >"$out/yade.log" 2>&1
tail -6 "$out/yade.log" | tee -a "$out/run.log"

echo "== 2, 3. LAMMPS, dry 10,000 and 100,000 spheres, 1 and 2 threads / ranks" | tee -a "$out/run.log"
"$here/lammps/run.sh" --repeats "$repeats" --out "$out/lammps" >"$out/lammps.log" 2>&1
grep -A5 "^ratio wetdem / LAMMPS" "$out/lammps.log" | tee -a "$out/run.log"

if [[ $skip_1m -eq 0 ]]; then
  cmake --build "$root/build/release" --target bench_spatial_order bench_memory -j2 >/dev/null
  echo "== 4. spatial order, 1,000,000 spheres (load $(cut -d' ' -f1 /proc/loadavg))" | tee -a "$out/run.log"
  OMP_NUM_THREADS=1 WETDEM_BENCH_LAW=table WETDEM_BRIDGE_TABLE="$out/yade/bridge-table.h5" \
    "$root/build/release/bench/capillary/bench_spatial_order" \
    --benchmark_filter='^(Dry|Bridge)Order/N:1000000/input:[01]/order:[01]/' \
    --benchmark_out="$out/spatial-order.json" --benchmark_out_format=json >"$out/spatial-order.log" 2>&1
  echo "load $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/spatial-order.log"
  echo "== 5. memory, 1,000,000 spheres (load $(cut -d' ' -f1 /proc/loadavg))" | tee -a "$out/run.log"
  OMP_NUM_THREADS=1 WETDEM_BRIDGE_TABLE="$out/yade/bridge-table.h5" \
    "$root/build/release/bench/capillary/bench_memory" 50 100 >"$out/memory.log" 2>&1
  echo "load $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/memory.log"
fi
python3 "$here/performance_summary.py" --dir "$out" --commit "$commit" --repeats "$repeats" | tee -a "$out/run.log"

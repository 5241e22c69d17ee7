#!/usr/bin/env bash
# wetdem's dry DEM against LAMMPS's gran/hooke/history on the same packing and pair lists (issue #20 item 1;
# README "Performance", docs/measurements.md "LAMMPS").
#
#   bench/lammps/run.sh [--packings "relaxed10000 relaxed100000"] [--steps 1000] [--warmup 100] [--repeats 3]
#   (--steps and --warmup are for 10,000 spheres; a packing of N spheres runs them x 10,000 / N, at least 50)
#                       [--ranks "1 2"] [--profile] [--packing-dir DIR] [--out DIR]
#
# Packings: the relaxed polydisperse packings of bench/yade (yade_prep relaxed: diameters 0.1-0.2 mm,
# beta(1, 1) by mass, radius expansion to 10 kPa at 0.5 deg, seed 1; relaxed100000 = relaxed10000 tiled
# 5 x 2 x 1), taken from --packing-dir (default out/bench-yade, the Yade benchmark's) or prepared there once
# (minutes). Each is written as a LAMMPS data file (lammps_data: atom_style sphere, SI).
# LAMMPS (Debian package lammps, `lmp`; installed if missing): in.granular, newton on, skin 0.1 mean radius
# (wetdem's), rebuild when a sphere moved half a skin (wetdem's rule), dt of wetdem's rule; 1 and 2 MPI ranks
# (mpirun -np R, OMP_NUM_THREADS=1). wetdem: bench_dem_packing --suction 0 (dry), 1 and 2 OpenMP threads.
# Per packing and repetition the runs alternate (LAMMPS 1 rank, wetdem 1 thread, LAMMPS 2 ranks, wetdem 2
# threads, then two 1-thread wetdem runs at once: the machine's ceiling for 2 workers), each with the load
# logged. Printed: ms per step, the pair-list size of both (must agree: the same
# pairs), the rebuilds, LAMMPS's timing breakdown (Pair, Neigh, Comm, Modify = integration, Other) and, with
# --profile, wetdem's own split from `perf record` (the top symbols, one thread).
# The physics differ where gran/hooke/history cannot follow wetdem (constant kn at the mean size instead of
# eq. (1) per pair, viscous instead of local damping): the work per step is the same (pairs, rebuilds), the
# trajectories are not.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
packings="relaxed10000 relaxed100000"
steps=1000
warmup=100
repeats=3
ranks="1 2"
profile=0
out="$root/out/bench-lammps"
packing_dir="$root/out/bench-yade"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --packings) packings="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --repeats) repeats="$2"; shift 2 ;;
    --ranks) ranks="$2"; shift 2 ;;
    --profile) profile=1; shift ;;
    --out) out="$2"; shift 2 ;;
    --packing-dir) packing_dir="$2"; shift 2 ;;
    -h|--help) sed -n '2,23p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if ! command -v lmp >/dev/null; then
  echo "run.sh: installing LAMMPS (Debian package lammps)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y lammps
fi
echo "run.sh: $(dpkg-query -W -f='LAMMPS ${Version}' lammps); wetdem $(git -C "$root" rev-parse --short HEAD)" \
  "$(git -C "$root" diff --quiet HEAD -- model cli || echo '(model/ or cli/ modified)')"
[[ -f "$root/build/release/build.ninja" ]] || cmake --preset release -S "$root" >/dev/null
cmake --build "$root/build/release" --target yade_prep lammps_data bench_dem_packing -j2 >/dev/null
prep="$root/build/release/bench/yade/yade_prep"
todata="$root/build/release/bench/lammps/lammps_data"
wetdem="$root/build/release/bench/yade/bench_dem_packing"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
mkdir -p "$packing_dir"
load() { echo "load $(cut -d' ' -f1-3 /proc/loadavg)"; }
# Waiting on a shared machine: wetdem's threads wait passively (OMP_WAIT_POLICY=PASSIVE, what the `wetdem`
# command sets for itself, cli/openmp_wait_policy.hpp; bench_dem_packing is a plain program, so it is set here
# unless the caller set a policy), Open MPI's ranks yield when idle (mpi_yield_when_idle 1). With the spinning
# defaults of both, a second core busy with other jobs made 2 workers 4-6x slower than 1 (measured).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
mpi=(mpirun --oversubscribe --mca mpi_yield_when_idle 1); [[ $(id -u) -eq 0 ]] && mpi+=(--allow-run-as-root)

summary="$out/summary.csv"
echo "packing,repetition,code,parallel,ms_per_step,cpu_ms_per_step,list_pairs,rebuilds,pair_pct,neigh_pct,comm_pct,modify_pct,other_pct,load1" > "$summary"
for pk in $packings; do
  txt="$packing_dir/$pk.txt"
  base="$packing_dir/relaxed10000.txt"
  if [[ ! -s "$txt" ]]; then
    [[ -s "$base" ]] || OMP_NUM_THREADS=1 "$prep" relaxed --n 1250 --r-min 5e-5 --r-max 1e-4 --seed 1 --tile 2,2,2 \
    --out "$base"
    case "$pk" in
      relaxed10000) ;;
      relaxed100000) "$prep" tile --packing "$base" --tile 5,2,1 --out "$txt" ;;
      *) echo "run.sh: no packing $txt and no recipe for '$pk'" >&2; exit 2 ;;
    esac
  fi
  "$todata" --packing "$txt" --out "$out/$pk.data" > "$out/$pk.vars"
  vars=(); while read -r k v; do vars+=(-var "$k" "$v"); done < "$out/$pk.vars"
  n=$(grep -c -v '^#' "$txt")
  nsteps=$(( steps * 10000 / n > 50 ? steps * 10000 / n : 50 )) nwarm=$(( warmup * 10000 / n ))
  echo "run.sh: $pk: $n spheres, $nsteps timed steps after $nwarm"
  for ((rep = 1; rep <= repeats; ++rep)); do
    for r in $ranks; do
      log="$out/lammps_${pk}_np${r}_r$rep.log"
      l=$(load)
      OMP_NUM_THREADS=1 "${mpi[@]}" -np "$r" lmp -in "$here/in.granular" -var data "$out/$pk.data" "${vars[@]}" \
        -var warmup "$nwarm" -var steps "$nsteps" -log "$log" -screen none
      python3 "$here/lammps_log.py" "$log" --packing "$pk" --repetition "$rep" --ranks "$r" --load "$l" \
        --summary "$summary"
      csv="$out/wetdem_${pk}_t${r}_r$rep.csv"
      l=$(load)
      OMP_NUM_THREADS="$r" "$wetdem" --packing "$txt" --suction 0 --warmup "$nwarm" --steps "$nsteps" --out "$csv" \
        > "${csv%.csv}.log"
      python3 - "$csv" "$pk" "$rep" "$r" "$l" "$summary" <<'PY'
import csv, sys
row = next(csv.DictReader(open(sys.argv[1])))
pk, rep, r, l, summary = sys.argv[2:7]
ms, cpu = float(row['step_wall_s']) * 1e3, float(row['step_cpu_s']) * 1e3
print('run.sh: %s rep %s wetdem    %s thread(s): %8.3f ms/step (%.3f CPU), %s list pairs, %s rebuilds (%s)'
      % (pk, rep, r, ms, cpu, row['list_pairs'], row['rebuilds'], l))
with open(summary, 'a') as f:
    f.write('%s,%s,wetdem,%s,%.6g,%.6g,%s,%s,,,,,,%s\n'
            % (pk, rep, r, ms, cpu, row['list_pairs'], row['rebuilds'], l.split()[1]))
PY
    done
    # The machine's own ceiling for 2 workers: two independent 1-thread wetdem runs at once (no
    # synchronisation, only the shared caches, memory and host): 2 x (1-thread time / their time).
    l=$(load)
    pids=()
    for k in a b; do
      OMP_NUM_THREADS=1 "$wetdem" --packing "$txt" --suction 0 --warmup "$nwarm" --steps "$nsteps" \
        --out "$out/wetdem_${pk}_2x1${k}_r$rep.csv" > /dev/null & pids+=($!)
    done
    wait "${pids[@]}"
    python3 - "$out/wetdem_${pk}_2x1a_r$rep.csv" "$out/wetdem_${pk}_2x1b_r$rep.csv" "$pk" "$rep" "$l" "$summary" <<'PY'
import csv, sys
rows = [next(csv.DictReader(open(f))) for f in sys.argv[1:3]]
pk, rep, l, summary = sys.argv[3:7]
ms = max(float(r['step_wall_s']) for r in rows) * 1e3
cpu = max(float(r['step_cpu_s']) for r in rows) * 1e3
print('run.sh: %s rep %s wetdem    2 x 1 thread at once: %8.3f ms/step (the slower; %.3f CPU) (%s)' % (pk, rep, ms, cpu, l))
with open(summary, 'a') as f:
    f.write('%s,%s,wetdem-2x1,2,%.6g,%.6g,%s,%s,,,,,,%s\n'
            % (pk, rep, ms, cpu, rows[0]['list_pairs'], rows[0]['rebuilds'], l.split()[1]))
PY
  done
  if [[ $profile -eq 1 ]]; then
    echo "run.sh: $pk, wetdem's split (perf record, 1 thread, $(load))"
    OMP_NUM_THREADS=1 perf record -F 499 -o "$out/perf_${pk}.data" -- "$wetdem" --packing "$txt" --suction 0 \
      --warmup 0 --steps "$nsteps" --out "$out/perf_${pk}.csv" > /dev/null 2>&1
    perf report -i "$out/perf_${pk}.data" --stdio --no-children --sort symbol 2>/dev/null \
      | awk '/^ +[0-9]/ && ++k <= 15' | tee "$out/perf_${pk}.txt"
  fi
done
python3 "$here/lammps_log.py" --table "$summary"

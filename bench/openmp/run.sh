#!/usr/bin/env bash
# OpenMP wait policy on a shared machine (issue #20 item 6): wall time of `wetdem run` on 2 threads with the
# policy wetdem chooses (OMP_WAIT_POLICY unset: wetdem sets PASSIVE itself, cli/openmp_wait_policy.hpp)
# against the runtime's spinning policy (OMP_WAIT_POLICY=ACTIVE), each with the other core idle and with it
# taken by a busy loop, and 1 thread as the baseline. The workload (wait-policy.toml) is OpenMP-bound: a
# relaxed capillary test of 100,000 spheres at one suction, STEPS DEM steps (pair forces, capillary network,
# integration: the loops wetdem runs on its threads). Configurations alternate within each repetition, so
# drifting load hits all alike; the load average is printed with every line. Ratios: against the 1-thread
# idle median, and the one that matters, ACTIVE / unset with the other core busy.
# Part 2: the runtime's own default (OMP_WAIT_POLICY unset in a plain program: libgomp spins GOMP_SPINCOUNT
# iterations, then sleeps), which `wetdem` never runs with, measured on bench_dem_packing (relaxed10000,
# 2 kPa, 2 threads, the other core busy): unset vs PASSIVE vs ACTIVE.
# Part 3: the DEM team's pause (dem/partner_core_watch.hpp: the lean steps on one thread while the other
# threads lack a core), on bench_dem_packing (relaxed10000, dry, 1000 steps): 1 and 2 threads, the other core
# busy and idle, alternating; the ratio that matters is 2 threads / 1 thread with the other core busy (no
# factor: about 1), and the pauses the team took.
# Usage: bench/openmp/run.sh [--wetdem W] [--repeats 3] [--steps 100] [--packing-dir DIR] [--out DIR]
#                            [--part 1|2|3|all]
#   --packing-dir: where bench/yade keeps relaxed10000.txt (default out/bench-yade; prepared there if missing)
# On a machine shared with other jobs the "idle" core is not idle: the load column says how busy it was.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
wetdem=$root/build/release/cli/wetdem
reps=3
steps=100
packing_dir=$root/out/bench-yade
out=$root/out/bench-openmp
part=all
while [[ $# -gt 0 ]]; do
  case "$1" in
    --wetdem) wetdem="$2"; shift 2 ;;
    --repeats) reps="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --packing-dir) packing_dir="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --part) part="$2"; shift 2 ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
cmake --build "$root/build/release" --target wetdem yade_prep bench_dem_packing -j2 >/dev/null
prep=$root/build/release/bench/yade/yade_prep
mkdir -p "$out" "$packing_dir"
base=$packing_dir/relaxed10000.txt
[[ -s "$base" ]] || OMP_NUM_THREADS=1 "$prep" relaxed --n 1250 --r-min 5e-5 --r-max 1e-4 --seed 1 --tile 2,2,2 \
    --out "$base"
[[ -s "$out/relaxed100000.txt" ]] || "$prep" tile --packing "$base" --tile 5,2,1 --out "$out/relaxed100000.txt"
[[ -s "$out/bridge-table.h5" ]] || "$wetdem" bridge-table --out "$out/bridge-table.h5" >/dev/null
cell=$(awk '$1 == "#" && $2 == "cell" {printf "[%.17g, %.17g, %.17g]", $3 * 1e3, $4 * 1e3, $5 * 1e3; exit}' \
  "$out/relaxed100000.txt")
scene=$out/wait-policy.toml
sed -e "s/@CELL_MM@/$cell/" -e "s/@STEPS@/$steps/" "$here/wait-policy.toml" > "$scene"
echo "run.sh: wetdem $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $steps relaxed steps of" \
  "100,000 spheres per run"
busy=
trap 'if [[ -n "$busy" ]]; then kill "$busy" 2>/dev/null || true; fi' EXIT

load() { cut -d' ' -f1 /proc/loadavg; }
# wall seconds of one run; $1 = threads, $2 = policy (unset|ACTIVE|PASSIVE), $3 = other core (idle|busy)
one_run() {
  local threads=$1 policy=$2 other=$3 start end
  busy=
  if [[ $other == busy ]]; then (while :; do :; done) & busy=$!; fi
  start=$(date +%s.%N)
  if [[ $policy == unset ]]; then
    env -u OMP_WAIT_POLICY OMP_NUM_THREADS="$threads" "$wetdem" run "$scene" --out "$out/run" --quiet >/dev/null
  else
    OMP_WAIT_POLICY=$policy OMP_NUM_THREADS="$threads" "$wetdem" run "$scene" --out "$out/run" --quiet >/dev/null
  fi
  end=$(date +%s.%N)
  if [[ -n $busy ]]; then kill "$busy"; wait "$busy" 2>/dev/null || true; fi
  busy=
  echo "$end - $start" | bc -l
}

median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
configs=("1 unset idle" "2 unset idle" "2 ACTIVE idle" "2 unset busy" "2 ACTIVE busy" "1 unset busy")
declare -A times
[[ $part == all || $part == 1 ]] && reps1=$reps || reps1=0
for ((r = 1; r <= reps1; ++r)); do
  for c in "${configs[@]}"; do
    read -r th pol oth <<<"$c"
    l0=$(load)
    t=$(one_run "$th" "$pol" "$oth")
    times[$c]+="$t "
    printf 'rep %d  threads %s  policy %-7s other core %-4s  %7.2f s  load %s -> %s\n' "$r" "$th" "$pol" "$oth" "$t" \
      "$l0" "$(load)"
  done
done

if [[ $reps1 -gt 0 ]]; then
base_t=$(echo "${times[1 unset idle]}" | median)
echo
echo "median of $reps, ratio against 1 thread, other core idle ($base_t s); 'unset' = wetdem's choice (PASSIVE)"
for c in "${configs[@]}"; do
  m=$(echo "${times[$c]}" | median)
  printf '  %-16s %7.2f s  %5.2fx   (all: %s)\n' "$c" "$m" "$(echo "$m / $base_t" | bc -l)" "${times[$c]}"
done
a=$(echo "${times[2 ACTIVE busy]}" | median) p=$(echo "${times[2 unset busy]}" | median)
printf 'other core busy: ACTIVE / wetdem'"'"'s PASSIVE = %.2fx\n' "$(echo "$a / $p" | bc -l)"
fi

steps_bench=$root/build/release/bench/yade/bench_dem_packing
# Part 2: the runtime's default in a plain program
if [[ $part == all || $part == 2 ]]; then
echo
echo "part 2: bench_dem_packing, relaxed10000, 2 kPa, 2 threads, other core busy: ms per DEM step (wall)"
declare -A step_ms
for ((r = 1; r <= reps; ++r)); do
  for pol in unset PASSIVE ACTIVE; do
    (while :; do :; done) & busy=$!
    l0=$(load)
    if [[ $pol == unset ]]; then
      env -u OMP_WAIT_POLICY OMP_NUM_THREADS=2 "$steps_bench" --packing "$base" --suction 2000 \
        --table-file "$out/bridge-table.h5" --warmup 20 --steps "$steps" --out "$out/policy.csv" >/dev/null
    else
      OMP_WAIT_POLICY=$pol OMP_NUM_THREADS=2 "$steps_bench" --packing "$base" --suction 2000 \
        --table-file "$out/bridge-table.h5" --warmup 20 --steps "$steps" --out "$out/policy.csv" >/dev/null
    fi
    kill "$busy"; wait "$busy" 2>/dev/null || true; busy=
    ms=$(python3 -c "import csv,sys; print('%.3f' % (float(next(csv.DictReader(open(sys.argv[1])))['step_wall_s']) * 1e3))" \
      "$out/policy.csv")
    step_ms[$pol]+="$ms "
    printf 'rep %d  policy %-7s  %8.3f ms/step  load %s -> %s\n' "$r" "$pol" "$ms" "$l0" "$(load)"
  done
done
p=$(echo "${step_ms[PASSIVE]}" | median)
for pol in unset PASSIVE ACTIVE; do
  m=$(echo "${step_ms[$pol]}" | median)
  printf '  %-8s median %8.3f ms/step  %5.2fx PASSIVE   (all: %s)\n' "$pol" "$m" "$(echo "$m / $p" | bc -l)" "${step_ms[$pol]}"
done
fi

# Part 3: the DEM team on a loaded machine
[[ $part == all || $part == 3 ]] || exit 0
echo
echo "part 3: bench_dem_packing, relaxed10000, dry, 1000 steps: ms per DEM step (wall), [team pauses]"
declare -A team_ms
for ((r = 1; r <= reps; ++r)); do
  line="rep $r"
  for other in busy idle; do
    for th in 1 2; do
      busy=
      if [[ $other == busy ]]; then (while :; do :; done) & busy=$!; fi
      OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=$th "$steps_bench" --packing "$base" --suction 0 --warmup 20 --steps 1000 \
        --out "$out/team.csv" >"$out/team.txt"
      if [[ -n $busy ]]; then kill "$busy"; wait "$busy" 2>/dev/null || true; fi
      busy=
      ms=$(python3 -c "import csv,sys; print('%.3f' % (float(next(csv.DictReader(open(sys.argv[1])))['step_wall_s']) * 1e3))" \
        "$out/team.csv")
      pauses=$(python3 -c "import csv,sys; print(next(csv.DictReader(open(sys.argv[1])))['team_pauses'])" "$out/team.csv")
      team_ms[$th $other]+="$ms "
      line+="  $th thread(s), other core $other: $ms [$pauses]"
    done
  done
  echo "$line  load $(load)"
done
for other in busy idle; do
  one=$(echo "${team_ms[1 $other]}" | median) two=$(echo "${team_ms[2 $other]}" | median)
  printf '  other core %-4s: 1 thread %.3f, 2 threads %.3f ms/step (medians): 2 threads / 1 = %.2fx the time\n' \
    "$other" "$one" "$two" "$(echo "$two / $one" | bc -l)"
done

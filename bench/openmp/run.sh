#!/usr/bin/env bash
# OpenMP wait policy on a shared machine (issue #20 item 6): wall time of `wetdem run` on 2 threads with the
# policy wetdem chooses (OMP_WAIT_POLICY unset: wetdem runs PASSIVE, cli/openmp_wait_policy.hpp) against the
# runtime's spinning policy (OMP_WAIT_POLICY=ACTIVE), each with the other core idle and with it taken by a busy
# loop, and 1 thread as the baseline. Configurations alternate within each repetition, so drifting load hits all
# alike; the load average is printed with every line. Ratios are against the baseline's median.
# Usage: bench/openmp/run.sh [WETDEM] [REPETITIONS]      (default build/release/cli/wetdem, 3)
# Measured 2026-12-23 16:00 UTC (load 0.1-1.6, 2 repetitions): every configuration 13.0-13.3 s, 1.00-1.02x,
# 1 thread as fast as 2: this workload (wait-policy.toml) is not bound by the OpenMP loops, so it cannot show
# the wait policy's effect yet. To do (issue #20 item 6): a relaxed workload whose 2 threads gain (the 10,000-
# sphere relaxed step of docs/measurements.md, 1.5x on an idle machine).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
wetdem=${1:-$here/../../build/release/cli/wetdem}
reps=${2:-3}
scene=$here/wait-policy.toml
work=$(mktemp -d)
trap 'kill "${busy:-}" 2>/dev/null || true; rm -rf "$work"' EXIT

load() { cut -d' ' -f1 /proc/loadavg; }
# wall seconds of one run; $1 = threads, $2 = policy (unset|ACTIVE|PASSIVE), $3 = other core (idle|busy)
one_run() {
  local threads=$1 policy=$2 other=$3 start end
  busy=
  if [[ $other == busy ]]; then (while :; do :; done) & busy=$!; fi
  start=$(date +%s.%N)
  if [[ $policy == unset ]]; then
    env -u OMP_WAIT_POLICY OMP_NUM_THREADS="$threads" "$wetdem" run "$scene" --out "$work/out" --quiet >/dev/null
  else
    OMP_WAIT_POLICY=$policy OMP_NUM_THREADS="$threads" "$wetdem" run "$scene" --out "$work/out" --quiet >/dev/null
  fi
  end=$(date +%s.%N)
  if [[ -n $busy ]]; then kill "$busy"; wait "$busy" 2>/dev/null || true; fi
  busy=
  echo "$end - $start" | bc -l
}

configs=("1 unset idle" "2 unset idle" "2 ACTIVE idle" "2 unset busy" "2 ACTIVE busy" "1 unset busy")
declare -A times
for ((r = 1; r <= reps; ++r)); do
  for c in "${configs[@]}"; do
    read -r th pol oth <<<"$c"
    t=$(one_run "$th" "$pol" "$oth")
    times[$c]+="$t "
    printf 'rep %d  threads %s  policy %-7s other core %-4s  %7.2f s  load %s\n' "$r" "$th" "$pol" "$oth" "$t" "$(load)"
  done
done

median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
base=$(echo "${times[1 unset idle]}" | median)
echo
echo "median of $reps, ratio against 1 thread, other core idle ($base s); 'unset' = wetdem's choice (PASSIVE)"
for c in "${configs[@]}"; do
  m=$(echo "${times[$c]}" | median)
  printf '  %-16s %7.2f s  %5.2fx\n' "$c" "$m" "$(echo "$m / $base" | bc -l)"
done

#!/usr/bin/env bash
# `wetdem verify --scheduler slurm` and `wetdem reference update --ensemble --scheduler slurm` on a one-node
# Slurm started here on localhost (one_node_slurm.sh) and stopped after, also on failure (trap):
#   1. three cheap cases as a job array, waited for: the collected summary.json equals a local verify's
#      (every row: value, reference, deviation, tolerance, status; every case's status), the script, task list
#      and per-task logs are beside the outputs;
#   2. the same with --no-wait (held: a report step or a second submission while it is queued is refused),
#      collected later by `wetdem verify --step report`; then --resume after an outcome was removed resubmits
#      that case only;
#   3. a task that dies (its case kills the run step): exit 1, the case and its task's log named;
#   4. a seed ensemble of 3 members as an array: the written band file equals a local generation's.
# Exit 77 (ctest SKIP_RETURN_CODE) with the reason where Slurm is not installed or the test is not root.
# usage: slurm_verify.sh WETDEM SOURCE_ROOT WORK_DIR
set -euo pipefail
wetdem=$1
root=$2
work=$3
here=$(cd "${0%/*}" && pwd)
. "$here/one_node_slurm.sh"
. "$here/../lib/fixture_case.sh"

reason=$(slurm_skip_reason)
if [ -n "$reason" ]; then
  echo "SKIPPED: $reason"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work"
trap stop_one_node_slurm EXIT # also on failure and on ctest's timeout (TERM) or ^C (INT)
trap 'exit 143' TERM
trap 'exit 130' INT
start_one_node_slurm "$work/cluster"
export OMP_NUM_THREADS=1
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cases=(--case closedform-lattice-swcc --case paper-air-entry-simple-cubic --case paper-critical-saturation)
slurm=(--scheduler slurm --slurm-partition wetdemtest --slurm-account wetdem-test --slurm-time 10 --slurm-poll 0.5)

# The gated content of two summaries: everything but wall times, date and host, each run's --out written as <out>.
same_summary() {
  python3 - "$1" "$2" << 'EOF'
import json, sys
def load(out):
    text = open(out + "/summary.json").read().replace(out, "<out>")
    d = json.loads(text)
    for k in ("date", "wall_seconds", "host"):  # when and where the report was written, not what it found
        d.pop(k, None)
    for c in d["cases"]:
        c.pop("run_seconds")
    return d
a, b = load(sys.argv[1]), load(sys.argv[2])
if a != b:
    for k in a:
        if a[k] != b.get(k):
            print("summary key %s differs:\n  local %s\n  slurm %s" % (k, str(a[k])[:400], str(b.get(k))[:400]))
    sys.exit(1)
print("summary.json equal: %d rows, %d cases" % (len(a["rows"]), len(a["cases"])))
EOF
}

echo "== local verify"
"$wetdem" verify --root "$root" --out "$work/local" "${cases[@]}" > "$work/local.log"

echo "== verify --scheduler slurm, waiting"
"$wetdem" verify --root "$root" --out "$work/slurm" "${cases[@]}" "${slurm[@]}" | tee "$work/slurm.log"
grep -q "^submitted Slurm job [0-9]*: 3 task(s)" "$work/slurm.log" || fail "no submission line"
grep -q "^slurm job [0-9]*: .* 3 finished, of 3" "$work/slurm.log" || fail "no final status line"
same_summary "$work/local" "$work/slurm" || fail "collected summary differs from the local run's"
for f in slurm/verify.sbatch slurm/tasks.tsv slurm/job.json slurm/logs/task-0.out slurm/logs/task-2.err; do
  [ -f "$work/slurm/$f" ] || fail "$f missing"
done
grep -q "^#SBATCH --partition=wetdemtest" "$work/slurm/slurm/verify.sbatch" || fail "partition not in the script"
grep -q "^#SBATCH --time=10" "$work/slurm/slurm/verify.sbatch" || fail "time not in the script"
grep -q "paper-critical-saturation on " "$work/slurm/slurm/logs/task-2.out" || fail "task 2 log"

echo "== verify --scheduler slurm --no-wait (held), --step report refused while queued, then collected"
"$wetdem" verify --root "$root" --out "$work/nowait" "${cases[@]}" "${slurm[@]}" --no-wait --slurm-option=--hold |
  tee "$work/nowait.log"
job=$(sed -n 's/^submitted Slurm job \([0-9]*\):.*/\1/p' "$work/nowait.log")
[ -n "$job" ] || fail "no job id printed"
grep -q "collect with" "$work/nowait.log" || fail "no collect hint"
set +e
"$wetdem" verify --root "$root" --out "$work/nowait" "${cases[@]}" --step report > /dev/null 2> "$work/early.err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "Slurm job $job .* still has 3 task(s) in the queue" "$work/early.err" ||
  fail "--step report while the job is queued: exit $rc, $(cat "$work/early.err")"
set +e
"$wetdem" verify --root "$root" --out "$work/nowait" "${cases[@]}" "${slurm[@]}" > /dev/null 2> "$work/again.err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q -- "--step all: Slurm job $job .* still has 3 task(s) in the queue" "$work/again.err" ||
  fail "a second submission while the job is queued: exit $rc, $(cat "$work/again.err")"
scontrol release "$job"
for _ in $(seq 1 240); do
  [ -z "$(squeue --noheader --jobs="$job" 2> /dev/null)" ] && break
  sleep 0.5
done
"$wetdem" verify --root "$root" --out "$work/nowait" "${cases[@]}" --step report > "$work/report.log"
same_summary "$work/local" "$work/nowait" || fail "summary collected by --step report differs"

echo "== --resume submits only the case without its outcome"
rm "$work/nowait/paper-critical-saturation/outcome.json"
"$wetdem" verify --root "$root" --out "$work/nowait" "${cases[@]}" "${slurm[@]}" --resume | tee "$work/resume.log"
grep -q "^--resume: 2 of 3 case(s) kept" "$work/resume.log" || fail "resume kept the wrong cases"
grep -q "^submitted Slurm job [0-9]*: 1 task(s)" "$work/resume.log" || fail "resume submitted other than 1 task"
same_summary "$work/local" "$work/nowait" || fail "summary after --resume differs"

echo "== a task that dies"
dies=$work/root-dies
mkdir -p "$dies/cases/dies" "$dies/reference"
fixture_case "$dies/cases/dies/case.toml" \
  "A fixture: the run step is killed (as by a time limit), so the task records nothing." verification \
  '[["sh", "-c", "kill -9 $PPID"]]' reference/r.csv true 'rel = 0, abs = 0.1'
cp "$root/tests/verification/roots/failing/reference/r.csv" "$dies/reference/r.csv"
set +e
"$wetdem" verify --root "$dies" --out "$work/dies" "${slurm[@]}" > "$work/dies.log" 2> "$work/dies.err"
rc=$?
set -e
cat "$work/dies.log" "$work/dies.err"
[ "$rc" -eq 1 ] || fail "a dead task: exit $rc, expected 1"
grep -q "dies (task 0): logs $work/dies/slurm/logs/task-0.out" "$work/dies.err" || fail "the dead task not named"
grep -q '"status": "FAIL"\|"passed": false' "$work/dies/summary.json" || fail "the report does not fail"

echo "== seed ensemble as an array"
for where in local slurm; do
  mkdir -p "$work/ens-$where/cases/ens" "$work/ens-$where/reference"
  fixture_case "$work/ens-$where/cases/ens/case.toml" \
    "A fixture: a three-seed ensemble of a script whose result depends on its seed." verification \
    '[["sh", "{case}/member.sh", "{out}"]]' reference/ensemble/ens/r.csv true 'abs = 0.1, k = 3' \
    "ensemble_members = 3" "ensemble_first_seed = 11"
  printf 'seed=1\nprintf "k,v\\n1,%%s\\n2,%%s\\n" "$seed" "$((seed * seed))" > "$1/r.csv"\n' \
    > "$work/ens-$where/cases/ens/member.sh"
done
"$wetdem" reference update --root "$work/ens-local" --case ens --ensemble --out "$work/ens-local/out" > /dev/null
"$wetdem" reference update --root "$work/ens-slurm" --case ens --ensemble --out "$work/ens-slurm/out" "${slurm[@]}" |
  tee "$work/ens.log"
grep -q "^submitted Slurm job [0-9]*: 3 task(s)" "$work/ens.log" || fail "no ensemble submission"
grep -q "seed 11: reused" "$work/ens.log" || fail "the collection did not reuse the members the tasks ran"
data() { grep -v '^#' "$1"; }
for f in r.csv r.members.csv; do
  diff <(data "$work/ens-local/reference/ensemble/ens/$f") <(data "$work/ens-slurm/reference/ensemble/ens/$f") ||
    fail "ensemble $f differs from the local generation's"
done
echo "ensemble files equal: $(data "$work/ens-slurm/reference/ensemble/ens/r.csv" | wc -l) lines"
echo "PASS"

# verify --resume (docs/faults.md "Runs that survive"): a verify stopped (SIGTERM) inside a case's long `wetdem
# run` goes on where it stopped: the commands finished before are not run again, the killed run continues
# from its checkpoint (--resume-or-start), and its files equal an uninterrupted run's byte for byte; a case
# whose commands all finished is kept; a record of another build or a changed command starts the case over.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/../lib/fixture_case.sh"
name=prepare-resume
attr() { h5dump -a /restart/$1 "$2" 2>/dev/null | sed -n 's/.*(0): *\([0-9]*\).*/\1/p'; }
"$W" run "$SCENES/$name.toml" --out ref --quiet >/dev/null || fail "uninterrupted run"

# The fixture case: a quick command (counts its runs), the random packing's preparation and suction test
# (a checkpoint at every check), then the compared result.
mkdir -p root/cases/c root/reference
cp "$SRC/../verification/roots/reported/reference/r.csv" root/reference/
cp "$SCENES/$name.toml" root/cases/c/
fixture_case root/cases/c/case.toml "A fixture of the fault suite: a case stopped inside its run." validation \
  "[[\"sh\", \"-c\", \"echo ran >> {out}/first.log\"], [\"{wetdem}\", \"run\", \"$name.toml\", \"--out\", \"{out}\", \"--quiet\", \"--checkpoint-interval\", \"0\"], [\"sh\", \"-c\", \"printf 'k,v\\\\n1,2\\\\n2,4.5\\\\n' > {out}/r.csv\"]]" \
  reference/r.csv false 'rel = 0, abs = 0.1'
case_dir=v/c
"$W" verify --root root --out v >stop.out 2>&1 &
v=$!
checks=0
while kill -0 $v 2>/dev/null; do
  [[ -n "$(attr stage $case_dir/$name.restart.h5)" ]] && checks=$((checks + 1))
  [[ $checks -ge 3 ]] && break # a few checkpoints into the preparation
  sleep 0.01
done
kill -TERM $v
wait $v
rc=$?
[[ $rc -eq 143 ]] && pass "verify stopped inside the run (exit 143)" || fail "stopped verify: exit $rc: $(cat stop.out)"
[[ -f $case_dir/$name.restart.h5 && ! -f $case_dir/$name.csv ]] && pass "the run's checkpoint kept, no curve yet" ||
  fail "after the stop: restart file or curve file wrong"
grep -q "echo ran >> " $case_dir/run-progress.json && [[ $(grep -c '^    "' $case_dir/run-progress.json) -eq 1 ]] &&
  pass "run-progress.json lists the one finished command" || fail "run-progress.json: $(cat $case_dir/run-progress.json)"

expect 0 "--resume: 1 of 3 command\(s\) finished earlier, kept" -- "$W" verify --root root --out v --resume
[[ $(wc -l <$case_dir/first.log) -eq 1 ]] && pass "the finished command did not run again" ||
  fail "the finished command ran again: $(cat $case_dir/first.log)"
grep -q "continuing the killed run in" $case_dir/run.log && pass "the killed run continued from its checkpoint" ||
  fail "run.log: $(tail -5 $case_dir/run.log)"
cmp -s $case_dir/$name.csv ref/$name.csv && cmp -s $case_dir/$name.h5 ref/$name.h5 &&
  pass "resumed through verify: files byte-identical to the uninterrupted run" || fail "resumed files differ"
[[ ! -f $case_dir/$name.restart.h5 ]] && pass "restart file removed" || fail "restart file left"
grep -q '"case": "c"' v/summary.json && pass "the report holds the case" || fail "report lacks the case"
no_temporaries v "verify --resume"

# Everything finished: --resume runs nothing and compares again.
before=$(sums $case_dir | grep -v -e run.log -e outcome.json -e run.json)
expect 0 "--resume: 3 of 3 command\(s\) finished earlier, kept" -- "$W" verify --root root --out v --resume
[[ "$(sums $case_dir | grep -v -e run.log -e outcome.json -e run.json)" == "$before" ]] &&
  pass "a finished case: no file rewritten" || fail "a finished case: files changed"

# A record of another build, or a changed command line: the case starts over.
sed -i 's/"build": "[^"]*"/"build": "0000000, GCC 0.0"/' $case_dir/run-progress.json
expect 0 "passed" -- "$W" verify --root root --out v --resume
grep -q "starting over (its commands ran with another build (0000000, GCC 0.0))" $case_dir/run.log &&
  grep -q "no restart file: a new run" $case_dir/run.log && pass "another build's record: the case started over" ||
  fail "another build: run.log: $(head -3 $case_dir/run.log)"
sed -i 's/echo ran >> /echo ran-again >> /' root/cases/c/case.toml
expect 0 "passed" -- "$W" verify --root root --out v --resume
grep -q "starting over (its command 1 changed)" $case_dir/run.log && [[ "$(cat $case_dir/first.log)" == ran-again ]] &&
  pass "a changed command: the case started over" || fail "changed command: run.log: $(head -3 $case_dir/run.log)"
# A case's run command that already says how to resume is run as written (not given the flag twice).
sed -i 's/"--checkpoint-interval", "0"/"--checkpoint-interval", "0", "--resume-or-start"/' root/cases/c/case.toml
expect 0 "passed" -- "$W" verify --root root --out v --resume
[[ $(grep -- "run $name.toml" $case_dir/run.log | grep -o -- "--resume-or-start" | wc -l) -eq 1 ]] &&
  pass "a command with --resume-or-start: run as written" || fail "run.log: $(grep -- "run $name" $case_dir/run.log)"
# Without --resume a verify starts every case over, as before.
"$W" verify --root root --out v >plain.out 2>&1 || fail "plain verify: $(cat plain.out)"
! grep -q -- "--resume" plain.out && ! grep -q "verify --resume" $case_dir/run.log &&
  pass "without --resume: no case resumed" || fail "plain verify resumed: $(cat plain.out)"
finish

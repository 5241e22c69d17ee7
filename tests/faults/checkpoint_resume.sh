# Checkpoints within long phases survive a kill (docs/faults.md "Runs that survive"): killed inside a random
# packing's radius expansion, inside its consolidation and inside a relaxed skeleton's relaxation, `wetdem
# run --resume` continues from the last checkpoint and the final files equal an uninterrupted run's byte for
# byte; the checkpoints themselves change nothing; SIGTERM says what is kept; a mechanics-only scene resumes
# too; a rule whose state runs along a relaxation (hysteresis) writes no checkpoint within it.
source "$(dirname "$0")/lib.sh"
toml=$SCENES/prepare-resume.toml
name=prepare-resume
attr() { h5dump -a /restart/$1 "$2" 2>/dev/null | sed -n 's/.*(0): *\([0-9]*\).*/\1/p'; }
stage_of() { attr stage "$1"; }
"$W" run "$toml" --out ref --quiet >/dev/null || fail "uninterrupted run"
"$W" run "$toml" --out every --quiet --checkpoint-interval 0 >/dev/null || fail "run with a checkpoint at every check"
cmp -s every/$name.csv ref/$name.csv && cmp -s every/$name.h5 ref/$name.h5 &&
  pass "checkpoints at every check leave the files byte-identical" || fail "checkpoints changed the result"
[[ ! -f every/$name.restart.h5 ]] && pass "restart file removed once complete" || fail "restart file left"

# kill -9 once the restart file holds a checkpoint of stage S (0 expansion, 1 consolidation), then resume.
for stage in 0 1; do
  dir=killed-$stage
  "$W" run "$toml" --out $dir --quiet --checkpoint-interval 0 >/dev/null 2>&1 &
  pid=$!
  seen=0
  while kill -0 $pid 2>/dev/null; do
    [[ "$(stage_of $dir/$name.restart.h5)" == "$stage" ]] && seen=$((seen + 1))
    [[ $seen -ge 3 ]] && break # a few checkpoints into the stage
    sleep 0.01
  done
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [[ $seen -lt 3 ]]; then fail "stage $stage: the run ended before it could be killed there"; continue; fi
  at=$(h5dump -a /restart/stage_steps $dir/$name.restart.h5 | sed -n 's/.*(0): *\([0-9]*\).*/\1/p')
  echo "killed in stage $stage at step $at of the stage"
  [[ ! -f $dir/$name.csv ]] && pass "stage $stage: no curve written before the test" || fail "stage $stage: curve file"
  expect 0 "wrote" -- "$W" run "$toml" --resume $dir --quiet
  cmp -s $dir/$name.csv ref/$name.csv && cmp -s $dir/$name.h5 ref/$name.h5 &&
    pass "stage $stage: resumed files byte-identical to the uninterrupted run" ||
    fail "stage $stage: resumed files differ from the uninterrupted run"
  no_temporaries $dir "stage $stage resumed"
  [[ ! -f $dir/$name.restart.h5 ]] && pass "stage $stage: restart file removed" || fail "stage $stage: restart left"
done

# SIGTERM inside the preparation: the message names the checkpoint and how to continue; before the first
# checkpoint it says there is nothing to resume, and --resume says so too.
"$W" run "$toml" --out term --quiet --checkpoint-interval 0 >/dev/null 2>term.err &
pid=$!
while kill -0 $pid 2>/dev/null && [[ ! -f term/$name.restart.h5 ]]; do sleep 0.005; done
kill -TERM $pid
wait $pid
rc=$?
[[ $rc -eq 143 ]] && pass "SIGTERM in the preparation: exit 143" || fail "SIGTERM: exit $rc"
grep -q "interrupted by SIGTERM; the preparation's checkpoint (radius expansion, step [0-9]*) is kept in term; continue with: wetdem run .* --resume term" \
  term.err && pass "SIGTERM: message names the checkpoint" || fail "SIGTERM: message: $(cat term.err)"
expect 0 "wrote" -- "$W" run "$toml" --resume term --quiet
cmp -s term/$name.h5 ref/$name.h5 && pass "SIGTERM: resumed file byte-identical" || fail "SIGTERM: resumed differs"
"$W" run "$toml" --out early --quiet --checkpoint-interval 3600 >/dev/null 2>early.err &
pid=$!
sleep 0.3
kill -TERM $pid
wait $pid
grep -q "interrupted by SIGTERM; nothing to resume yet (a preparation writes its first checkpoint after 3600 s): run it again" \
  early.err && pass "SIGTERM before the first checkpoint: message" || fail "early SIGTERM: message: $(cat early.err)"
expect 2 "no restart file" -- "$W" run "$toml" --resume early --quiet

# A mechanics-only scene (no suction test): its prepared snapshot after a resume equals an uninterrupted one.
sed '/^\[bridges\]/,$d' "$toml" >mech.toml
"$W" run mech.toml --out mech-ref --quiet >/dev/null || fail "mechanics-only uninterrupted run"
"$W" run mech.toml --out mech --quiet --checkpoint-interval 0 >/dev/null 2>&1 &
pid=$!
while kill -0 $pid 2>/dev/null && [[ "$(stage_of mech/$name.restart.h5)" != 1 ]]; do sleep 0.01; done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
expect 0 "wrote" -- "$W" run mech.toml --resume mech --quiet
cmp -s mech/$name.h5 mech-ref/$name.h5 && pass "mechanics-only: resumed snapshot byte-identical" ||
  fail "mechanics-only: resumed snapshot differs"
[[ ! -f mech/$name.restart.h5 ]] && pass "mechanics-only: restart file removed" || fail "mechanics-only: restart left"

# Inside a relaxed skeleton's relaxation: the same packing relaxed at 2 and 10 kPa (the second relaxation
# about 1000 steps, 20 checks), killed in the second once its checkpoint is 300 steps in.
sed -e 's/^fixed = true/fixed = false/' -e 's/skeleton = "fixed"/skeleton = "relaxed"/' \
  -e 's/^name = "prepare-resume"/name = "relaxed-random"/' "$toml" >relaxed.toml
printf '[relaxation]\nunbalanced_force = 0.001\nmax_steps = 20000\n' >>relaxed.toml
"$W" run relaxed.toml --out rel-ref --quiet >/dev/null || fail "relaxed uninterrupted run"
"$W" run relaxed.toml --out rel --quiet --checkpoint-interval 0 >/dev/null 2>rel.err &
pid=$!
while kill -0 $pid 2>/dev/null && ! [[ "$(attr steps_done rel/relaxed-random.restart.h5)" == 1 &&
  "$(attr relax_steps rel/relaxed-random.restart.h5)" -ge 300 ]]; do sleep 0.01; done
kill -TERM $pid 2>/dev/null
wait $pid
echo "killed in relaxation 2 at step $(attr relax_steps rel/relaxed-random.restart.h5)"
grep -q "interrupted by SIGTERM; the first 1 suction step(s) and a checkpoint of relaxation 2 (step [0-9]*) are kept in rel; continue with" \
  rel.err && pass "SIGTERM in a relaxation: message names the checkpoint" || fail "relaxation SIGTERM: $(cat rel.err)"
expect 0 "wrote" -- "$W" run relaxed.toml --resume rel --quiet
cmp -s rel/relaxed-random.csv rel-ref/relaxed-random.csv && cmp -s rel/relaxed-random.h5 rel-ref/relaxed-random.h5 &&
  pass "relaxation: resumed files byte-identical to the uninterrupted run" || fail "relaxation: resumed files differ"
[[ ! -f rel/relaxed-random.restart.h5 ]] && pass "relaxation: restart file removed" || fail "relaxation: restart left"
# hysteresis: its fused pairs change along the relaxation and are not in a snapshot: no checkpoint within.
sed -e 's/variant = "reduce"/variant = "hysteresis"\nband_deg = 1/' relaxed.toml >hyst.toml
"$W" run hyst.toml --out hyst --quiet --checkpoint-interval 0 >/dev/null 2>&1 &
pid=$!
within=0
while kill -0 $pid 2>/dev/null; do
  [[ -n "$(attr relax_steps hyst/relaxed-random.restart.h5)" ]] && within=1
  sleep 0.01
done
wait $pid
[[ -f hyst/relaxed-random.csv ]] || fail "hysteresis: the run did not complete"
[[ $within -eq 0 ]] && pass "hysteresis: no checkpoint within a relaxation" || fail "hysteresis: checkpoint within"
finish

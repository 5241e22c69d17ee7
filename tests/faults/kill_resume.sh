# kill -9 at a random suction step, then `wetdem run --resume`: the final files equal an uninterrupted run's
# byte for byte (a relaxed skeleton, which restarts its DEM state, and a fixed lattice).
source "$(dirname "$0")/lib.sh"
for scene in relaxed-fcc lattice-sc; do
  toml=$SCENES/$scene.toml
  "$W" run "$toml" --out ref-$scene --quiet >/dev/null || fail "$scene: uninterrupted run"
  steps=$(($(wc -l <ref-$scene/$scene.csv) - 1))
  for attempt in 1 2; do
    k=$((1 + RANDOM % (steps - 2))) # kill once the curve holds k steps
    dir=killed-$scene-$attempt
    "$W" run "$toml" --out $dir --quiet >/dev/null 2>&1 &
    pid=$!
    while kill -0 $pid 2>/dev/null && [[ $(cat $dir/$scene.csv 2>/dev/null | wc -l) -le $k ]]; do sleep 0.002; done
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    rows=$(($(cat $dir/$scene.csv 2>/dev/null | wc -l) - 1))
    echo "$scene: killed at $rows of $steps steps (aimed at $k)"
    if [[ -f $dir/$scene.restart.h5 ]]; then
      expect 0 "wrote" -- "$W" run "$toml" --resume $dir --quiet
    fi
    if cmp -s $dir/$scene.csv ref-$scene/$scene.csv && cmp -s $dir/$scene.h5 ref-$scene/$scene.h5; then
      pass "$scene: resumed files byte-identical to the uninterrupted run"
    else
      fail "$scene: resumed files differ from the uninterrupted run"
    fi
    no_temporaries $dir "$scene resumed"
    [[ ! -f $dir/$scene.restart.h5 ]] && pass "$scene: restart file removed once complete" ||
      fail "$scene: restart file left after completion"
  done
done
# A resume that cannot be: nothing to resume, or another scene text.
expect 2 "no restart file" -- "$W" run "$SCENES/lattice-sc.toml" --resume ref-lattice-sc
"$W" run "$SCENES/relaxed-fcc.toml" --out other --quiet >/dev/null 2>&1 &
pid=$!
while kill -0 $pid 2>/dev/null && [[ $(cat other/relaxed-fcc.csv 2>/dev/null | wc -l) -le 2 ]]; do sleep 0.002; done
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
sed 's/30\]/40]/' "$SCENES/relaxed-fcc.toml" >changed.toml
before=$(sums other)
expect 2 "another scene text" -- "$W" run changed.toml --resume other
same_files "$before" other "resume refused"
finish

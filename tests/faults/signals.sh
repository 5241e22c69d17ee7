# SIGTERM and SIGINT end a run cleanly: one message, exit 143 / 130, the finished steps kept (and resumable),
# no temporary file left.
source "$(dirname "$0")/lib.sh"
toml=$SCENES/relaxed-fcc.toml
"$W" run "$toml" --out ref --quiet >/dev/null || fail "uninterrupted run"
for sig in TERM INT; do
  dir=sig-$sig
  "$W" run "$toml" --out $dir --quiet >$sig.out 2>$sig.err &
  pid=$!
  while kill -0 $pid 2>/dev/null && [[ $(cat $dir/relaxed-fcc.csv 2>/dev/null | wc -l) -le 2 ]]; do sleep 0.002; done
  kill -$sig $pid
  wait $pid
  rc=$?
  expected=$([[ $sig == TERM ]] && echo 143 || echo 130)
  [[ $rc -eq $expected ]] && pass "SIG$sig: exit $rc" || fail "SIG$sig: exit $rc, expected $expected"
  grep -q "interrupted by SIG$sig; the first [0-9]* suction step(s) are kept in $dir; continue with: wetdem run .* --resume $dir" \
    $sig.err && pass "SIG$sig: message" || fail "SIG$sig: message: $(cat $sig.err)"
  no_temporaries $dir "SIG$sig"
  rows=$(($(wc -l <$dir/relaxed-fcc.csv) - 1))
  [[ $rows -ge 2 ]] && pass "SIG$sig: $rows finished steps kept" || fail "SIG$sig: only $rows steps kept"
  expect 0 "wrote" -- "$W" run "$toml" --resume $dir --quiet
  cmp -s $dir/relaxed-fcc.h5 ref/relaxed-fcc.h5 && cmp -s $dir/relaxed-fcc.csv ref/relaxed-fcc.csv &&
    pass "SIG$sig: resumed files byte-identical" || fail "SIG$sig: resumed files differ"
done
finish

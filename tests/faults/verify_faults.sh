# verify under faults: a second verify into a live one's --out is refused (exit 2) and the first completes
# intact; a case past its timeout_s is stopped and fails naming the limit; SIGTERM is forwarded to the running
# case command, verify waits for it and exits 143, leaving no orphan.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/../lib/fixture_case.sh"
root() { # root NAME TIMEOUT_LINE COMMAND...: a fixture root whose case runs COMMAND, then writes its result
  local dir=$1 timeout=$2
  mkdir -p $dir/cases/c $dir/reference
  cp "$SRC/../verification/roots/reported/reference/r.csv" $dir/reference/
  fixture_case $dir/cases/c/case.toml "A fixture of the fault suite." validation \
    "[[\"sh\", \"-c\", \"$3\"], [\"sh\", \"-c\", \"printf 'k,v\\\\n1,2\\\\n2,4.5\\\\n' > {out}/r.csv\"]]" \
    reference/r.csv false 'rel = 0, abs = 0.1' ${timeout:+"$timeout"}
}
root slow "" "sleep 2"
"$W" verify --root slow --out shared >first.out 2>&1 &
first=$!
while [[ ! -s shared/.wetdem-verify.lock ]]; do sleep 0.05; done
expect 2 "--out .*/shared: another wetdem verify \(pid $first\) is writing there" -- "$W" verify --root slow --out shared
expect 2 "another wetdem verify" -- "$W" verify --root slow --case c --out shared
wait $first
rc=$?
[[ $rc -eq 0 ]] && grep -q "c: reported" first.out && pass "the first verify completed (exit 0, case c reported)" ||
  fail "the first verify: exit $rc: $(cat first.out)"
grep -q '"case": "c"' shared/summary.json && pass "its report holds case c" || fail "report lacks case c"
expect 0 "passed" -- "$W" verify --root slow --out shared # the lock is released when its holder ends

root timeout "timeout_s = 1" "sleep 30"
start=$(date +%s)
expect 1 "timed out after 1 s \(timeout_s\)" -- "$W" verify --root timeout --out t
[[ $(($(date +%s) - start)) -le 10 ]] && pass "timeout stopped the case within seconds" || fail "timeout too late"

root signal "" "sleep 31.25"
"$W" verify --root signal --out s >sig.out 2>&1 &
v=$!
child=""
for _ in $(seq 100); do
  child=$(pgrep -f "sleep 31.25" | head -1)
  [[ -n "$child" ]] && break
  sleep 0.05
done
[[ -n "$child" ]] || fail "the case command did not start"
kill -TERM $v
wait $v
rc=$?
[[ $rc -eq 143 ]] && pass "verify exit 143 on SIGTERM" || fail "verify exit $rc on SIGTERM: $(cat sig.out)"
grep -q "interrupted by SIGTERM" sig.out && pass "verify message" || fail "verify message: $(cat sig.out)"
if pgrep -f "sleep 31.25" >/dev/null; then
  fail "the case command outlived verify"
  kill $child
else
  pass "no orphan case command"
fi
finish

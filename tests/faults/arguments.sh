# Arguments checked before anything is opened, ranges that mean something, memory estimated before it is
# allocated, an unwritable output folder found before the work, stale temporaries of killed runs removed.
source "$(dirname "$0")/lib.sh"
echo "earlier good content" >e.csv
expect 2 "bridge law 'foo'" -- "$W" bridge-accuracy --out e.csv --laws toroidal foo
[[ "$(cat e.csv)" == "earlier good content" ]] && pass "e.csv untouched" || fail "e.csv changed"
expect 2 "--suction = .*r Su / gamma" -- "$W" bridge --law toroidal --r1 1e-4 --r2 1e-4 --gap 0 --suction 1e75 --json
expect 0 '"force": 4\.3' -- "$W" bridge --law toroidal --r1 1e-4 --r2 1e-4 --gap 0 --suction 1e5 --json
expect 2 "diameter = .*subnormal" -- "$W" closed-form --packing cubic --diameter 1e-320 --suction 10 --json
sed -e 's/suction_max_kPa = 100$/suction_max_kPa = 1e297/' "$SCENES/lattice-sc.toml" >huge-suction.toml
expect 2 "suction .* Pa gives r Su / gamma = .* the bridge laws hold up to 1e\+06" -- "$W" run huge-suction.toml --out o --quiet
sed -e 's/count = 40/count = 100000000/' "$SCENES/prepare-small.toml" >huge-count.toml
expect 2 "1e\+08 spheres\) needs about .* GiB, more than the .* GiB" -- "$W" run huge-count.toml --out o --quiet
expect 2 "--points 100000000 needs about .* GiB" -- "$W" reference closed-form --packing cubic --diameter 2e-4 \
  --suction-min 100 --suction-max 1e5 --points 100000000 --out c.csv
expect 2 "table grid .* needs about .* GiB" -- "$W" bridge-table --out t.h5 --ratio-nodes 40000 --suction-nodes 4000 --gap-nodes 400
expect 2 "more than the 9.31e-10 GiB of --memory-limit" -- "$W" --memory-limit 1e-9 bridge-table --out t.h5 --ratio-nodes 4 --suction-nodes 4 --gap-nodes 4
[[ ! -e t.h5 && ! -e c.csv ]] && pass "refused commands wrote nothing" || fail "a refused command wrote a file"
touch not-a-folder
expect 2 "--out not-a-folder/x: cannot create the folder" -- "$W" run "$SCENES/lattice-sc.toml" --out not-a-folder/x --quiet
if [[ $(id -u) -eq 0 ]] && mkdir -p ro && mount -t tmpfs -o size=1m,ro tmpfs ro 2>/dev/null; then
  start=$(date +%s)
  expect 2 "--out ro: folder not writable: Read-only file system" -- "$W" run "$SCENES/relaxed-fcc.toml" --out ro --quiet
  [[ $(($(date +%s) - start)) -le 2 ]] && pass "read-only --out refused before the run" || fail "read-only --out found late"
  umount ro
else
  echo "skipped (needs root): read-only --out on a read-only tmpfs"
fi
# A stale temporary of a process that is gone is removed by the next writer in that folder; a live one stays.
mkdir -p stale
sleep 30 &
live=$!
dead=$(sh -c 'echo $$')
touch stale/lattice-sc.csv.tmp.$dead stale/other.h5.tmp.$live
"$W" run "$SCENES/lattice-sc.toml" --out stale --quiet >/dev/null
[[ ! -e stale/lattice-sc.csv.tmp.$dead ]] && pass "stale temporary removed" || fail "stale temporary left"
[[ -e stale/other.h5.tmp.$live ]] && pass "a live process's temporary kept" || fail "a live temporary removed"
kill $live
finish

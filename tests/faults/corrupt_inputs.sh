# Damaged inputs are refused with exit 2 and a message naming the file and what is wrong, before any output
# is touched: snapshots (NaN, far-away positions, a sphere wider than the cell, infinite velocities, a flag
# of 2, a flipped bit caught by the Fletcher32 checksum) and bridge tables (a NaN node, a flipped bit, a
# patched grid attribute, a node count that is not a whole number).
source "$(dirname "$0")/lib.sh"
"$W" run "$SCENES/prepare-small.toml" --out . --quiet >/dev/null || fail "preparing the snapshot"
cat >from-snapshot.toml <<'TOML'
[scene]
name = "from-snapshot"
[packing]
kind = "snapshot"
file = "s.h5"
[particles]
fixed = true
[bridges]
law = "toroidal"
[fusion]
variant = "paper"
max_me = 8
[suction_test]
path = "wetting"
suction_min_kPa = 1
suction_max_kPa = 100
points = 5
TOML
cp prepare-small.h5 s.h5
"$W" run from-snapshot.toml --out good --quiet >/dev/null || fail "run from the good snapshot"
before=$(sums good)
snapshot_case() { # snapshot_case REGEX fault_tool-args...
  local regex=$1
  shift
  cp prepare-small.h5 s.h5
  "$TOOL" "$@" || fail "fault_tool $*"
  expect 2 "$regex" -- "$W" run from-snapshot.toml --out good --quiet
}
snapshot_case "s.h5: damaged or invalid snapshot: /particles/position of particle 0 is not finite" set s.h5 /particles/position 0 nan
snapshot_case "s.h5: damaged or invalid snapshot: /particles/position of particle 3 lies outside the cell" set s.h5 /particles/position 10 1e10
snapshot_case "s.h5: damaged or invalid snapshot: radius of particle 1 = 0.01 m exceeds half the smallest cell length" set s.h5 /particles/radius 1 0.01
snapshot_case "s.h5: damaged or invalid snapshot: /particles/velocity of particle 2 is not finite" set s.h5 /particles/velocity 7 inf
snapshot_case "s.h5: damaged or invalid snapshot: /particles/fixed of particle 4 must be 0 or 1" set s.h5 /particles/fixed 4 2
snapshot_case "s.h5: cannot read dataset /particles/position: the file is damaged" flip s.h5 /particles/position
same_files "$before" good "refused snapshots"

"$W" bridge-table --out t.h5 --ratio-max 2 --ratio-nodes 4 --suction-nodes 4 --gap-nodes 4 >/dev/null || fail "table"
bridge_table() { "$W" bridge --law table --table tt.h5 --r1 1e-4 --r2 1e-4 --gap 0 --suction 1000 --contact-angle 0 --json; }
cp t.h5 tt.h5
expect 0 '"volume": [0-9]' -- bridge_table
table_case() {
  local regex=$1
  shift
  cp t.h5 tt.h5
  "$TOOL" "$@" || fail "fault_tool $*"
  expect 2 "$regex" -- bridge_table
}
table_case "tt.h5': dataset 'nodes' holds a non-finite value" set tt.h5 /nodes 5 nan
table_case "tt.h5': dataset 'nodes' cannot be read: the file is damaged" flip tt.h5 /nodes
table_case "tt.h5': the grid attributes differ from the checksummed dataset 'grid'" attr tt.h5 / suction_max 2e4
table_case "tt.h5': attribute 'ratio_nodes' = 4.5.*whole number" attr tt.h5 / ratio_nodes 4.5
finish

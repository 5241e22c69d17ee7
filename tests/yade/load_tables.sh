#!/bin/sh
# Yade 2023.02a loads the tables `wetdem bridge-yade-tables` writes (issue #15 item 2: it used to reject them,
# "Problem regarding the capillary file structure ... Will segfault"). On table nodes (a file's ratio, a block's
# D*, a row's P*) Yade's trilinear interpolation returns the node's values, so Yade's meniscus must equal the
# row wetdem wrote: V*, F*, delta1, delta2 to rel 1e-9 (the two spheres' positions give D* back to ~1e-15; the
# rest is Yade's interpolation arithmetic at weights 0 and 1). Skipped (77) where Yade is not installed
# (apt-get install yade). Usage: load_tables.sh WETDEM WORKDIR
set -eu
wetdem=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
yade=$(command -v yade || command -v yadedaily || true)
[ -n "$yade" ] || { echo "skipped: Yade is not installed (apt-get install yade)"; exit 77; }
rm -rf "$work" && mkdir -p "$work/tables"
"$wetdem" bridge-yade-tables --dir "$work/tables" --distances 12 --pressures 40 --p-min 0.05 --p-max 1e3

fail=0
# $1 = ratio name, $2 = block number (1-based), $3 = row number within the block (1-based, not the last)
check_node() {
  row=$(awk -v blk="$2" -v want="$3" 'NR == 2 {next} NR > 2 && rows == 0 {b++; rows = $1; k = 0; next}
        NR > 2 {rows--; k++; if (b == blk && k == want) print $1, $2, $3, $4, $5, $6}' "$work/tables/M(r=$1)")
  [ -n "$row" ] || { echo "FAIL: M(r=$1) has no row $3 in block $2"; fail=1; return; }
  set -- "$1" $row
  (cd "$work" && "$yade" -n -x "$here/load_tables.py" "$work/tables" "$1" "$2" "$3" "$work/yade-$1.txt" \
    > "$work/yade-$1.log" 2>&1) || { echo "FAIL: Yade exited with an error on M(r=$1):"; tail -20 "$work/yade-$1.log"; fail=1; return; }
  if grep -q "Problem regarding the capillary file structure" "$work/yade-$1.log"; then
    echo "FAIL: Yade rejected M(r=$1)"; fail=1; return
  fi
  read -r v f d1 d2 < "$work/yade-$1.txt"
  awk -v r="$1" -v d="$2" -v p="$3" -v V="$4" -v F="$5" -v A="$6" -v B="$7" -v v="$v" -v f="$f" -v a="$d1" -v b="$d2" '
    function rel(x, y) { return (x > y ? x - y : y - x) / (y > 0 ? y : -y) }
    BEGIN { bad = rel(v, V) > 1e-9 || rel(f, F) > 1e-9 || rel(a, A) > 1e-9 || rel(b, B) > 1e-9
            printf "%s: M(r=%s) node D* %s P* %s: wetdem V* %s F* %s delta1 %s delta2 %s; Yade %s %s %s %s\n",
                   bad ? "FAIL" : "ok", r, d, p, V, F, A, B, v, f, a, b
            exit bad }' || fail=1
}
check_node 1 3 10
check_node 1.5 5 20
check_node 4 2 30
exit $fail

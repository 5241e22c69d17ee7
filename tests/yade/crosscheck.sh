#!/bin/sh
# ctest "yade: contacts-only menisci, per-bridge fusion numbers and volumes" (issue #15 item 2). Skipped (77)
# where Yade is not installed (apt-get install yade). Usage: crosscheck.sh WETDEM CROSSCHECK_WETDEM WORKDIR
#
# One packing, two codes, per bridge (pair of ids):
#  * packing: 2400 fixed spheres in a periodic cell, radii 50, 100, 200 um (PSD span 4), neighbours overlapping
#    (crosscheck_wetdem packing); Yade's body ids = wetdem's indices = the file's order.
#  * tables: `wetdem bridge-yade-tables --law young-laplace` with P* = Su R2 / gamma nodes at 2^(k/4).
#  * suctions: Su = 2^e gamma / r0, e = -2, 0, 2, 4 (364 Pa to 23.3 kPa), so that every bridge is on a table
#    node: ratio R2/R1 in {1, 2, 4} (files M(r=1), M(r=2), M(r=4)), D* = 0 (contacts; overlaps count as
#    touching in both codes), P* = 2^e R2 / r0 a row. Yade's trilinear interpolation then returns the row the
#    writer computed, so the volumes must agree to the law's own reproducibility (compare.py states it), not
#    to an interpolation error.
#  * Yade 2023.02a: createDistantMeniscii=False, fusionDetection=True, binaryFusion=False (crosscheck.py).
#  * wetdem: network "contacts", angle_rule "yade-id-order", fusion variant reduce (crosscheck_wetdem).
# compare.py: the bridge sets equal, every fusion number equal, volumes and forces within the tolerance.
set -eu
wetdem=$1 tool=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
yade=$(command -v yade || command -v yadedaily || true)
[ -n "$yade" ] || { echo "skipped: Yade is not installed (apt-get install yade)"; exit 77; }
rm -rf "$work" && mkdir -p "$work/tables"
"$wetdem" bridge-yade-tables --dir "$work/tables" --law young-laplace --distances 4 --pressures 42 \
  --p-min 0.125 --p-max 128 > "$work/tables.log"
"$tool" packing --out "$work/packing.txt"
suctions=$(python3 -c "print(','.join(repr(2.0 ** e * 0.0728 / 5e-5) for e in (-2, 0, 2, 4)))")
"$tool" bridges --packing "$work/packing.txt" --suctions-Pa "$suctions" --out "$work/wetdem.csv"
"$tool" bridges --packing "$work/packing.txt" --suctions-Pa "$suctions" --out "$work/wetdem-own.csv" \
  --angle-rule own > /dev/null
"$tool" bridges --packing "$work/packing.txt" --suctions-Pa "$suctions" --out "$work/wetdem-within-rupture.csv" \
  --network within-rupture > /dev/null
(cd "$work" && "$yade" -n -x "$here/crosscheck.py" "$work/packing.txt" "$work/tables" "$suctions" "$work/yade.csv") \
  > "$work/yade.log" 2>&1 || { echo "FAIL: Yade exited with an error:"; tail -20 "$work/yade.log"; exit 1; }
grep "^yade:" "$work/yade.log" || true
python3 "$here/compare.py" "$work/yade.csv" "$work/wetdem.csv" --packing "$work/packing.txt" \
  --control "angle_rule own=$work/wetdem-own.csv" --control "network within-rupture=$work/wetdem-within-rupture.csv"

#!/bin/sh
# One packing of the convergence study: the paper variant and a regularised rule (smooth or hysteresis) at
# each band, each a scene
# written from TEMPLATE into OUT (beside the snapshots the preparation scenes wrote) and run there; then the
# convergence table (convergence.sh, beside this script).
# Usage: run_bands.sh WETDEM TEMPLATE OUT NAME RULE BAND_DEG... (bands from the widest, each half the last)
# Writes OUT/NAME-paper.csv, OUT/NAME-RULE-bBAND.csv and OUT/NAME-RULE-convergence.csv.
set -eu
wetdem=$1
template=$2
out=$3
name=$4
rule=$5
shift 5
here=$(dirname "$0")
mkdir -p "$out"
run() { # run SCENE_NAME FUSION_LINES
  sed -e "s|@NAME@|$1|" -e "s|@FUSION@|$2|" "$template" >"$out/$1.toml"
  "$wetdem" run "$out/$1.toml" --out "$out" --quiet >/dev/null
}
run "$name-paper" 'variant = "paper"'
runs=""
for band in "$@"; do
  run "$name-$rule-b$band" "variant = \"$rule\"\\nband_deg = $band"
  runs="$runs $band=$out/$name-$rule-b$band.csv"
done
# shellcheck disable=SC2086 # one argument per band
sh "$here/convergence.sh" "$out/$name-$rule-convergence.csv" "$out/$name-paper.csv" $runs

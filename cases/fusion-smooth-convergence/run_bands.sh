#!/bin/sh
# One packing of the convergence study: the paper variant and a regularised rule (smooth or hysteresis) at
# each band, each a scene
# written from TEMPLATE into OUT (beside the snapshots the preparation scenes wrote) and run there; then the
# convergence table (convergence.sh, beside this script; SCRIPTS is the folder cases/scripts).
# Usage: run_bands.sh WETDEM SCRIPTS TEMPLATE OUT NAME RULE BAND_DEG... (bands from the widest, each half the
# last)
# Writes OUT/NAME-paper.csv, OUT/NAME-RULE-bBAND.csv and OUT/NAME-RULE-convergence.csv.
set -eu
wetdem=$1
scripts=$2
template=$3
out=$4
name=$5
rule=$6
shift 6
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
sh "$here/convergence.sh" "$scripts/paired_curves.awk" "$out/$name-$rule-convergence.csv" "$out/$name-paper.csv" $runs

#!/bin/sh
# Settling of the relaxed steps of the speed/accuracy study (cases/speed-accuracy-study, its templates read
# as they are) under one fusion rule: PSD 1 packings of N spheres prepared once (seed 1, density scaling, as
# speed-accuracy-study-full), table law, relaxed skeleton in a fixed periodic cell, tolerance t (unbalanced
# force t, kinetic ratio t^2), drying path 0.5-100 kPa in 8 steps, max_steps per suction.
#   sh fusion_settle.sh WETDEM OUT N RULE [band_deg] [t=1e-3] [max_steps=30000]
# RULE: a [fusion] variant (paper, smooth, hysteresis, none); band_deg for smooth and hysteresis.
# Writes OUT/nN/prepare.h5 (reused when its scene is unchanged), OUT/bridge-table.h5 (reused), and
# OUT/nN/RULE[-bBAND]-t<t>.csv (wetdem run's curve: relaxation_steps, equilibrium, unbalanced_force per step)
# with its .timing.json.
set -eu
wetdem=$1
out=$2
n=$3
rule=$4
band=${5:-}
t=${6:-1e-3}
max_steps=${7:-30000}
study=$(dirname "$0")/../speed-accuracy-study
dir="$out/n$n"
mkdir -p "$dir"
sed -e "s|@NAME@|prepare|" -e "s|@SEED@|1|" -e "s|@COUNT@|$n|" "$study/prepare.toml.in" >"$dir/prepare.toml.new"
echo "density_scaling = true" >>"$dir/prepare.toml.new"
if ! cmp -s "$dir/prepare.toml.new" "$dir/prepare.toml" || [ ! -f "$dir/prepare.h5" ]; then
  mv "$dir/prepare.toml.new" "$dir/prepare.toml"
  "$wetdem" run "$dir/prepare.toml" --out "$dir" --quiet --timing "$dir/prepare.timing.json" >/dev/null
fi
rm -f "$dir/prepare.toml.new"
# the study's table (study.sh table_args)
[ -f "$out/bridge-table.h5" ] || "$wetdem" bridge-table --out "$out/bridge-table.h5" --ratio-max 2 --ratio-nodes 9 \
  --suction-min 1e-2 --suction-max 1e3 --suction-nodes 81 --gap-nodes 49 >/dev/null
name="$rule"
fusion="variant = \"$rule\""
if [ -n "$band" ]; then
  name="$rule-b$band"
  fusion="variant = \"$rule\"\\nband_deg = $band"
fi
name="$name-t$t"
kinetic=$(awk -v t="$t" 'BEGIN { printf "%.3g", t * t }')
sed -e "s|@NAME@|$name|" -e "s|@SNAPSHOT@|prepare.h5|" -e "s|@FIXED@|false|" -e "s|@LAW@|table|" \
  -e "s|@SKELETON@|relaxed|" -e "s|@SUCTIONS@|0.5, 1, 2, 5, 10, 20, 50, 100|" -e "s|@TABLE@|$out/bridge-table.h5|" \
  -e "s|^variant = \"paper\"|$fusion|" "$study/setting.toml.in" >"$dir/$name.toml"
printf '\n[contact]\nfriction_deg = 30\n\n[relaxation]\nunbalanced_force = %s\nkinetic_ratio = %s\nmax_steps = %s\n' \
  "$t" "$kinetic" "$max_steps" >>"$dir/$name.toml"
"$wetdem" run "$dir/$name.toml" --out "$dir" --quiet --timing "$dir/$name.timing.json" >/dev/null

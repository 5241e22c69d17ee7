#!/bin/sh
# The stability map (issue #16): settles or not, steps taken and residual unbalanced force of relaxed suction
# steps over r Su / gamma x radius span x contact angle x equilibrium tolerance x fusion rule.
#
#   sh map.sh WETDEM CASE_DIR OUT [spans="1 4 20"] [angles="0 40 80"] [tolerances="1e-1 1e-2 1e-3"]
#             [variants="paper smooth"] [x="1e-3 ... 1e6"] [max_steps=10000]
#
# Per span S: CASE_DIR/prepare-spanS.toml prepares the packing once (its snapshot in OUT). Per span, angle,
# tolerance and variant one relaxed scene (cell.toml.in) runs the drying path whose suctions give the values
# `x` of r Su / gamma with r = d_max / 2 of the span's PSD (the largest radius it can hold, so x never exceeds
# the bridge laws' 1e6 on any sphere); each suction step of that path is one cell, starting from the state
# the step before ended in. Resumable: rerun into the same OUT, it keeps the paths that finished with an
# unchanged scene and continues a killed one from its restart file (run_path below).
#
# Writes to OUT:
#   map.csv        one row per cell: cell,variant,span,angle_deg,tolerance,r_su_over_gamma,suction_Pa,settled,
#                  relaxation_steps,unbalanced_force,residual_over_tolerance,kinetic_ratio,saturation,
#                  mean_fusion_number (deterministic for the seed: gated against a golden run)
#   summary.csv    per group (variant/tT, variant/all, variant/xX, variant/spanS over the other axes): cells,
#                  unsettled, relaxation_steps (sum), largest residual_over_tolerance
#   checks.csv     invariant violations per check (all 0 on any toolchain; map.sh exits 1 otherwise)
#   fig-VARIANT-settled.csv, fig-VARIANT-unsettled.csv   the cells of one rule, for the figures
#   fig-unsettled-VARIANT-spanS.csv   per x, the unsettled cells of one rule and span (over angles, tolerances)
#   <cell scene>.csv/.h5/.toml/.timing.json   each run (wall times: never gated)
set -eu
WETDEM=$1
CASE=$2
OUT=$3
shift 3
spans="1 4 20"
angles="0 40 80"
tolerances="1e-1 1e-2 1e-3"
variants="paper smooth"
x="1e-3 1e-2 1e-1 1 2 5 10 20 50 1e2 1e3 1e4 1e5 1e6"
max_steps=10000
for arg in "$@"; do
  case $arg in
  spans=*) spans=${arg#*=} ;;
  angles=*) angles=${arg#*=} ;;
  tolerances=*) tolerances=${arg#*=} ;;
  variants=*) variants=${arg#*=} ;;
  x=*) x=${arg#*=} ;;
  max_steps=*) max_steps=${arg#*=} ;;
  *)
    echo "map.sh: unknown argument '$arg' (allowed: spans= angles= tolerances= variants= x= max_steps=)" >&2
    exit 2
    ;;
  esac
done
mkdir -p "$OUT"
gamma=0.0728 # N/m, as cell.toml.in

# run_path NAME: run OUT/NAME.toml.new as OUT/NAME.toml. Resumable: a path whose scene text is unchanged and
# that finished (its timing file written after its curve) is kept; one that was killed continues from its
# restart file (`wetdem run --resume`, byte-identical to an uninterrupted run); a changed scene starts afresh
# (a new packing snapshot changes no scene text, so a changed preparation discards every path of its span).
run_path() {
  if cmp -s "$OUT/$1.toml.new" "$OUT/$1.toml" 2>/dev/null; then
    rm -f "$OUT/$1.toml.new"
    if [ -f "$OUT/$1.restart.h5" ]; then
      "$WETDEM" run "$OUT/$1.toml" --resume "$OUT" --quiet --timing "$OUT/$1.timing.json" >/dev/null
      return
    fi
    if [ -f "$OUT/$1.timing.json" ]; then return; fi
  else
    mv "$OUT/$1.toml.new" "$OUT/$1.toml"
    rm -f "$OUT/$1.timing.json" "$OUT/$1.restart.h5"
    case $1 in prepare-span*) rm -f "$OUT"/*-span"${1#prepare-span}"-*.timing.json ;; esac
  fi
  "$WETDEM" run "$OUT/$1.toml" --out "$OUT" --quiet --timing "$OUT/$1.timing.json" >/dev/null
}

echo "cell,variant,span,angle_deg,tolerance,r_su_over_gamma,suction_Pa,settled,relaxation_steps,unbalanced_force,residual_over_tolerance,kinetic_ratio,saturation,mean_fusion_number" >"$OUT/map.csv.tmp"
for span in $spans; do
  prep="$CASE/prepare-span$span.toml"
  [ -f "$prep" ] || {
    echo "map.sh: no preparation scene $prep for span $span" >&2
    exit 2
  }
  cp "$prep" "$OUT/prepare-span$span.toml.new"
  run_path "prepare-span$span"
  d_max=$(sed -n 's/^d_max_mm *= *\([0-9.eE+-]*\).*/\1/p' "$prep")
  # suctions (kPa) of the x values: Su = x gamma / r_max
  suctions=$(echo "$x" | awk -v g="$gamma" -v d="$d_max" '{ for (i = 1; i <= NF; i++) printf "%s%.17g", (i > 1 ? ", " : ""), $i * g / (0.5 * d * 1e-3) / 1e3 }')
  for angle in $angles; do
    for t in $tolerances; do
      kinetic=$(awk -v t="$t" 'BEGIN { printf "%.3g", t * t }')
      for variant in $variants; do
        name="$variant-span$span-angle$angle-t$t"
        sed -e "s|@NAME@|$name|" -e "s|@SNAPSHOT@|prepare-span$span.h5|" -e "s|@T@|$t|" -e "s|@KINETIC@|$kinetic|" \
          -e "s|@MAX_STEPS@|$max_steps|" -e "s|@ANGLE@|$angle|" -e "s|@VARIANT@|$variant|" \
          -e "s|@SUCTIONS@|$suctions|" "$CASE/cell.toml.in" >"$OUT/$name.toml.new"
        run_path "$name"
        # the curve's columns by name; one cell per suction step, in the order of x
        awk -F, -v xs="$x" -v v="$variant" -v s="$span" -v a="$angle" -v t="$t" '
          NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; n = split(xs, xv, " "); next }
          { k = NR - 1
            printf "%s/span%s/angle%s/t%s/x%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%.17g,%s,%s,%s\n", v, s, a, t, xv[k], v, s, a, t,
              xv[k], $c["suction_Pa"], $c["equilibrium"], $c["relaxation_steps"], $c["unbalanced_force"],
              $c["unbalanced_force"] / t, $c["kinetic_ratio"], $c["saturation"], $c["mean_fusion_number"] }
          END { if (NR - 1 != n) { printf "map.sh: %d suction steps, %d values of x\n", NR - 1, n > "/dev/stderr"; exit 2 } }' \
          "$OUT/$name.csv" >>"$OUT/map.csv.tmp"
      done
    done
  done
done
mv "$OUT/map.csv.tmp" "$OUT/map.csv"

# summary.csv: per rule and tolerance, per rule, per rule and x, per rule and span
awk -F, 'NR == 1 { next }
  function add(g) { if (!(g in cells)) name[++n] = g; cells[g]++; steps[g] += $9; if ($8 == 0) { bad[g]++; if ($11 > worst[g]) worst[g] = $11 } }
  { add($2 "/t" $5); add($2 "/all"); add($2 "/x" $6); add($2 "/span" $3) }
  END { print "group,cells,unsettled,relaxation_steps,largest_unsettled_residual_over_tolerance"
        for (i = 1; i <= n; i++) { g = name[i]; printf "%s,%d,%d,%d,%.17g\n", g, cells[g], bad[g], steps[g], worst[g] } }' \
  "$OUT/map.csv" >"$OUT/summary.csv"

# figure data: the cells of each rule, settled and not
for variant in $variants; do
  for state in settled unsettled; do
    want=1
    [ $state = settled ] || want=0
    awk -F, -v v="$variant" -v w="$want" 'NR == 1 { print "r_su_over_gamma,relaxation_steps,residual_over_tolerance"; next }
      $2 == v && $8 == w { print $6 "," $9 "," $11 }' "$OUT/map.csv" >"$OUT/fig-$variant-$state.csv"
  done
  for span in $spans; do
    awk -F, -v v="$variant" -v s="$span" -v xs="$x" 'NR == 1 { next }
      $2 == v && $3 == s { cells[$6]++; if ($8 == 0) bad[$6]++ }
      END { print "r_su_over_gamma,unsettled,cells"; n = split(xs, xv, " ")
            for (k = 1; k <= n; k++) printf "%s,%d,%d\n", xv[k], bad[xv[k]], cells[xv[k]] }' \
      "$OUT/map.csv" >"$OUT/fig-unsettled-$variant-span$span.csv"
  done
done

# Invariants that hold on any toolchain (a count per check; all 0, else exit 1): every number finite; Sr in
# [0, 1]; no step beyond max_steps; a settled cell meets its unbalanced-force tolerance; an unsettled one spent
# max_steps; relaxations stop at a check (multiples of 50 steps, EquilibriumCriterion::check_every).
awk -F, -v m="$max_steps" 'NR == 1 { next }
  function finite(v) { return v == v + 0 && v != "inf" && v != "-inf" && v != "nan" && v != "-nan" && v + 0 < 1e300 && v + 0 > -1e300 }
  { for (i = 6; i <= 14; i++) if (!finite($i)) { nf++; break }
    if ($13 < 0 || $13 > 1) sr++
    if ($9 > m) over++
    if ($8 == 1 && $10 > $5) loose++
    if ($8 == 0 && $9 != m) early++
    if ($9 % 50 != 0) off++ }
  END { print "check,violations"
        printf "non_finite_cells,%d\nsr_out_of_range,%d\nsteps_over_max,%d\nsettled_above_tolerance,%d\nunsettled_before_max_steps,%d\nsteps_off_check_interval,%d\n", nf, sr, over, loose, early, off
        exit (nf + sr + over + loose + early + off > 0) }' "$OUT/map.csv" >"$OUT/checks.csv" || {
  echo "map.sh: invariant violated (see $OUT/checks.csv)" >&2
  cat "$OUT/checks.csv" >&2
  exit 1
}

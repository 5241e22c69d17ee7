#!/bin/sh
# The speed/accuracy study (issues #7, #8): bridge law x skeleton x particle count x equilibrium tolerance.
#
#   sh study.sh WETDEM CASE_DIR OUT [sizes="400"] [laws="young-laplace table toroidal"]
#               [tolerances="1e-1 1e-2"] [suctions_kPa="1, 3, 10, 30"] [seed=1] [table_args="..."]
#               [max_steps=200000] [threads=1] [reference=young-laplace]
#               [tolerances.young-laplace="..."] [tolerances.table="..."] [tolerances.toroidal="..."]
#               [prepare_density_scaling=false] [smooth_tolerances="..."]
#
# Per particle count N: one mechanics-only scene prepares the packing (radius expansion) and writes its
# snapshot; every setting then starts from that snapshot (scenes built from setting.toml.in): fixed skeleton
# once per law, relaxed skeleton (fixed cell) once per law and unbalanced-force tolerance (`tolerances`, or
# a law's own list `tolerances.LAW`; `none`: that law on the fixed skeleton only). The reference of each N is the most accurate setting: the `reference`
# law (young-laplace unless told), relaxed, at its tightest (smallest) tolerance. Where the reference law is
# not young-laplace, law-check.csv states what that costs: the reference law against young-laplace, both
# relaxed, at every tolerance both were run at. `smooth_tolerances` (none unless told) adds, for the reference
# law, relaxed settings with the regularised fusion rule ([fusion] variant = "smooth", its default band) and
# the coupled kinetic energy ([relaxation] kinetic_energy = "coupled": without it a rattler spinning free of
# contacts holds the 10 kPa step unsettled at force balance, docs/fusion.md), named LAW-smooth-relaxed-ufT and
# compared, as every setting, with the reference (the paper variant): its error is the rule's difference. A relaxed step that runs out of max_steps is kept (its state
# after max_steps) and counted in the column unsettled_suctions. Errors by
# `wetdem swcc-diff` (rows by suction_Pa). Wall times by `wetdem run --timing` (JSON), kept out of the
# deterministic tables. OpenMP threads: 1 by default (results are bitwise the same on any thread count; on a
# shared, loaded machine the relaxed runs wait in libgomp with 2 threads: 100 spheres, toroidal, 2 suctions
# 3.8 s with 2 threads against 0.61 s with 1 at load 7.6, ~90 % in libgomp's spin loop by perf at load ~13).
#
# Writes to OUT:
#   study.csv      setting,particles,law,skeleton,unbalanced_force,sr_max_abs,sr_rms_abs,
#                  suction_stress_max_rel,suction_stress_rms_rel,unsettled_suctions,relaxation_steps,reference
#                  (deterministic: gated against a golden run)
#   law-check.csv  setting,particles,law,unbalanced_force,sr_max_abs,sr_rms_abs,suction_stress_max_rel,
#                  suction_stress_rms_rel: the reference law against young-laplace (only if they differ)
#   tolerance.csv  per N and law (relaxed): the loosest tolerance whose Sr lies within 0.005 (0.5 % of
#                  saturation) of the same law's tightest tolerance at every suction (issue #8), deterministic
#   timing.csv     setting,particles,...,threads,preparation_s,suction_test_s,sr_max_abs,... (wall time,
#                  machine-dependent; preparation_s is the one shared preparation of that N)
#   pareto-<law>-<skeleton>.csv   the timing rows of one law and skeleton, for the Pareto figure
set -eu

WETDEM=$1
CASE=$2
OUT=$3
shift 3
sizes="400"
laws="young-laplace table toroidal"
tolerances="1e-1 1e-2"
suctions="1, 3, 10, 30"
seed=1
max_steps=200000
threads=1
reference=young-laplace
prepare_density_scaling=false
tol_young_laplace="" tol_table="" tol_toroidal=""
smooth_tolerances=""
table_args="--ratio-max 2 --ratio-nodes 9 --suction-min 1e-2 --suction-max 1e3 --suction-nodes 81 --gap-nodes 49"
for arg in "$@"; do
  case $arg in
  sizes=*) sizes=${arg#sizes=} ;;
  laws=*) laws=${arg#laws=} ;;
  tolerances=*) tolerances=${arg#tolerances=} ;;
  suctions_kPa=*) suctions=${arg#suctions_kPa=} ;;
  seed=*) seed=${arg#seed=} ;;
  max_steps=*) max_steps=${arg#max_steps=} ;;
  table_args=*) table_args=${arg#table_args=} ;;
  threads=*) threads=${arg#threads=} ;;
  reference=*) reference=${arg#reference=} ;;
  prepare_density_scaling=true | prepare_density_scaling=false) prepare_density_scaling=${arg#*=} ;;
  tolerances.young-laplace=*) tol_young_laplace=${arg#*=} ;;
  tolerances.table=*) tol_table=${arg#*=} ;;
  tolerances.toroidal=*) tol_toroidal=${arg#*=} ;;
  smooth_tolerances=*) smooth_tolerances=${arg#*=} ;;
  *)
    echo "study.sh: unknown argument '$arg' (allowed: sizes= laws= tolerances= tolerances.young-laplace= tolerances.table= tolerances.toroidal= smooth_tolerances= reference= prepare_density_scaling=true|false suctions_kPa= seed= max_steps= table_args= threads=)" >&2
    exit 2
    ;;
  esac
done
mkdir -p "$OUT"
OMP_NUM_THREADS=$threads
export OMP_NUM_THREADS

# law_tolerances LAW: that law's relaxed tolerances (its own list, else the common one)
law_tolerances() {
  case $1 in
  young-laplace) own=$tol_young_laplace ;;
  table) own=$tol_table ;;
  toroidal) own=$tol_toroidal ;;
  *) own="" ;;
  esac
  if [ "$own" = none ]; then echo ""; elif [ -n "$own" ]; then echo "$own"; else echo "$tolerances"; fi
}

# ascending LIST: tolerances sorted numerically (POSIX sort -n does not read 1e-2)
ascending() {
  for t in $1; do echo "$t"; done | awk '{ printf "%.17g %s\n", $1, $1 }' | sort -n -k1,1 | awk '{ print $2 }'
}

# The tightest tolerance (the smallest number) of the reference law is the reference's.
case " $laws " in
*" $reference "*) ;;
*)
  echo "study.sh: the reference law '$reference' is not in laws='$laws'" >&2
  exit 2
  ;;
esac
tightest=$(ascending "$(law_tolerances "$reference")" | head -n 1)
[ -n "$tightest" ] || {
  echo "study.sh: the reference law '$reference' has no relaxed tolerance" >&2
  exit 2
}

# json_number FILE KEY: a number from the flat JSON that `wetdem run --timing` writes.
json_number() {
  sed -n "s/.*\"$2\": *\([-0-9.eE+]*\).*/\1/p" "$1"
}

# diff_row RESULT REFERENCE: "sr_max_abs,sr_rms_abs,suction_stress_max_rel,suction_stress_rms_rel"
# (a failed swcc-diff stops the study: exit 2)
diff_row() {
  "$WETDEM" swcc-diff "$1" "$2" --columns saturation suction_stress_Pa >"$OUT/diff.tmp" || exit 2
  awk -F, '$1 == "saturation" { sr = $3 "," $4 } $1 == "suction_stress_Pa" { ss = $5 "," $6 } END { print sr "," ss }' "$OUT/diff.tmp"
  rm -f "$OUT/diff.tmp"
}

# write_setting DIR NAME LAW SKELETON TOLERANCE VARIANT: the scene of one setting.
write_setting() {
  dir=$1 name=$2 law=$3 skeleton=$4 tol=$5 variant=$6
  fixed=true
  if [ "$skeleton" = relaxed ]; then fixed=false; fi
  sed -e "s|@NAME@|$name|" -e "s|@SNAPSHOT@|prepare.h5|" -e "s|@FIXED@|$fixed|" -e "s|@LAW@|$law|" \
    -e "s|@SKELETON@|$skeleton|" -e "s|@SUCTIONS@|$suctions|" -e "s|@TABLE@|$OUT/bridge-table.h5|" \
    -e "s|^variant = \"paper\"|variant = \"$variant\"|" "$CASE/setting.toml.in" >"$dir/$name.toml.tmp"
  if [ "$law" != table ]; then
    grep -v '^table_file = ' "$dir/$name.toml.tmp" >"$dir/$name.toml"
  else
    cp "$dir/$name.toml.tmp" "$dir/$name.toml"
  fi
  rm -f "$dir/$name.toml.tmp"
  if [ "$skeleton" = relaxed ]; then
    # tolerance t: unbalanced force ratio t and kinetic/elastic energy ratio t^2 (the defaults 1e-2 and 1e-4
    # at t = 1e-2; the kinetic energy is quadratic in the out-of-balance velocities). With the default 1e-4
    # kept, the kinetic criterion decides alone at t >= 3e-2 (measured: identical curves at 1e-1 and 3e-2).
    kinetic=$(awk -v t="$tol" 'BEGIN { printf "%.3g", t * t }')
    printf '\n[contact]\nfriction_deg = 30\n\n[relaxation]\nunbalanced_force = %s\nkinetic_ratio = %s\nmax_steps = %s\n' \
      "$tol" "$kinetic" "$max_steps" >>"$dir/$name.toml"
    if [ "$variant" != paper ]; then echo 'kinetic_energy = "coupled"' >>"$dir/$name.toml"; fi
  fi
}

# setting_name LAW:SKELETON:TOLERANCE[:VARIANT]: sets law, skeleton, tol, variant (paper unless given) and
# name (LAW[-VARIANT]-SKELETON[-ufTOLERANCE], the paper variant unnamed)
setting_name() {
  law=${1%%:*} rest=${1#*:}
  skeleton=${rest%%:*} rest=${rest#*:}
  tol=${rest%%:*} variant=paper
  case $rest in *:*) variant=${rest#*:} ;; esac
  name=$law
  if [ "$variant" != paper ]; then name="$name-$variant"; fi
  name="$name-$skeleton"
  if [ "$skeleton" = relaxed ]; then name="$name-uf$tol"; fi
}

# relaxation_row CSV: "unsettled_suctions,relaxation_steps" of one result (columns matched by name)
relaxation_row() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "relaxation_steps") s = i; if ($i == "equilibrium") e = i }; next }
    { if (s) steps += $s; if (e && $e == 0) unsettled++ } END { printf "%d,%d\n", unsettled, steps }' "$1"
}

# run_setting DIR NAME: run it, keep its wall time.
run_setting() {
  "$WETDEM" run "$1/$2.toml" --out "$1" --quiet --timing "$1/$2.timing.json" >/dev/null
}

case " $laws " in
*" table "*)
  [ -f "$OUT/bridge-table.h5" ] || "$WETDEM" bridge-table --out "$OUT/bridge-table.h5" $table_args >/dev/null
  ;;
esac

rm -f "$OUT"/pareto-*.csv
echo "setting,particles,law,skeleton,unbalanced_force,sr_max_abs,sr_rms_abs,suction_stress_max_rel,suction_stress_rms_rel,unsettled_suctions,relaxation_steps,reference" >"$OUT/study.csv"
if [ "$reference" != young-laplace ]; then
  echo "setting,particles,law,unbalanced_force,sr_max_abs,sr_rms_abs,suction_stress_max_rel,suction_stress_rms_rel" >"$OUT/law-check.csv"
else
  rm -f "$OUT/law-check.csv"
fi
echo "setting,particles,law,skeleton,unbalanced_force,threads,preparation_s,suction_test_s,sr_max_abs,suction_stress_max_rel" >"$OUT/timing.csv"
echo "setting,particles,law,tolerance_sr_within_0.005,sr_max_abs_at_that_tolerance" >"$OUT/tolerance.csv"

for n in $sizes; do
  dir="$OUT/n$n"
  mkdir -p "$dir"
  sed -e "s|@NAME@|prepare|" -e "s|@SEED@|$seed|" -e "s|@COUNT@|$n|" "$CASE/prepare.toml.in" >"$dir/prepare.toml.new"
  # density scaling (README, DEM): the preparation's inertia only; every setting runs with the real one
  if [ "$prepare_density_scaling" = true ]; then echo "density_scaling = true" >>"$dir/prepare.toml.new"; fi
  # the snapshot is reused only if its scene is unchanged; a new packing invalidates every setting's result
  if ! cmp -s "$dir/prepare.toml.new" "$dir/prepare.toml" || [ ! -f "$dir/prepare.h5" ]; then
    rm -f "$dir"/*.timing.json "$dir/prepare.h5"
    mv "$dir/prepare.toml.new" "$dir/prepare.toml"
    "$WETDEM" run "$dir/prepare.toml" --out "$dir" --quiet --timing "$dir/prepare.timing.json" >/dev/null
  fi
  rm -f "$dir/prepare.toml.new"
  prep_s=$(json_number "$dir/prepare.timing.json" packing_s)

  settings=""
  for law in $laws; do
    settings="$settings $law:fixed:-"
    for t in $(law_tolerances "$law"); do settings="$settings $law:relaxed:$t"; done
  done
  for t in $smooth_tolerances; do settings="$settings $reference:relaxed:$t:smooth"; done
  for s in $settings; do
    setting_name "$s"
    # a rerun into the same OUT reuses a result only if its scene file is unchanged (resumable big runs)
    [ -f "$dir/$name.toml" ] && cp "$dir/$name.toml" "$dir/$name.toml.old" || rm -f "$dir/$name.toml.old"
    write_setting "$dir" "$name" "$law" "$skeleton" "$tol" "$variant"
    if ! cmp -s "$dir/$name.toml" "$dir/$name.toml.old"; then
      rm -f "$dir/$name.csv" "$dir/$name.timing.json" "$dir/$name.restart.h5"
      run_setting "$dir" "$name"
    elif [ -f "$dir/$name.restart.h5" ]; then
      # killed in a relaxed run: continue from its last finished suction step (byte-identical result)
      "$WETDEM" run "$dir/$name.toml" --resume "$dir" --quiet --timing "$dir/$name.timing.json" >/dev/null
    elif [ ! -f "$dir/$name.timing.json" ]; then
      rm -f "$dir/$name.csv"
      run_setting "$dir" "$name"
    fi
    rm -f "$dir/$name.toml.old"
  done

  ref_name="$reference-relaxed-uf$tightest"
  ref="$dir/$ref_name.csv"
  [ -f "$ref" ] || {
    echo "study.sh: the reference setting ($reference, relaxed, $tightest) was not run" >&2
    exit 2
  }
  for s in $settings; do
    setting_name "$s"
    errors=$(diff_row "$dir/$name.csv" "$ref")
    echo "n$n/$name,$n,$law,$skeleton,$tol,$errors,$(relaxation_row "$dir/$name.csv"),n$n/$ref_name" >>"$OUT/study.csv"
    run_s=$(json_number "$dir/$name.timing.json" suction_test_s)
    sr_max=${errors%%,*}
    ss_max=$(echo "$errors" | cut -d, -f3)
    row="n$n/$name,$n,$law,$skeleton,$tol,$threads,$prep_s,$run_s,$sr_max,$ss_max"
    echo "$row" >>"$OUT/timing.csv"
    pareto="$OUT/pareto-${name%-uf*}.csv" # LAW[-VARIANT]-SKELETON
    [ -f "$pareto" ] || echo "setting,particles,suction_test_s,sr_max_abs,suction_stress_max_rel" >"$pareto"
    # the reference itself (error 0) has no place on log axes
    [ "$name" = "$ref_name" ] || echo "n$n/$name,$n,$run_s,$sr_max,$ss_max" >>"$pareto"
  done

  # Issue #8: per law, the loosest tolerance whose Sr, and that of every tighter one, stays within 0.005 of
  # that law's tightest tolerance at every suction.
  for law in $laws; do
    best="none" best_err="" within=1
    law_ascending=$(ascending "$(law_tolerances "$law")")
    law_tightest=$(echo "$law_ascending" | head -n 1)
    [ -n "$law_tightest" ] || continue
    for t in $law_ascending; do
      err=$(diff_row "$dir/$law-relaxed-uf$t.csv" "$dir/$law-relaxed-uf$law_tightest.csv" | cut -d, -f1)
      awk -v e="$err" 'BEGIN { exit !(e < 0.005) }' || within=0
      if [ $within = 1 ]; then best=$t best_err=$err; fi
    done
    echo "n$n/$law,$n,$law,$best,$best_err" >>"$OUT/tolerance.csv"
  done

  # What the reference law costs: it against young-laplace, both relaxed, at every common tolerance.
  if [ "$reference" != young-laplace ]; then
    for t in $(law_tolerances young-laplace); do
      case " $(law_tolerances "$reference") " in *" $t "*) ;; *) continue ;; esac
      [ -f "$dir/young-laplace-relaxed-uf$t.csv" ] || continue
      errors=$(diff_row "$dir/$reference-relaxed-uf$t.csv" "$dir/young-laplace-relaxed-uf$t.csv")
      echo "n$n/$reference-vs-young-laplace-uf$t,$n,$reference,$t,$errors" >>"$OUT/law-check.csv"
    done
  fi
done

#!/bin/sh
# The paper's studies at its size in two readings (issue #15 item 3): each sample of SAMPLES (one line per
# sample: name, PSD, generation friction, suction range) is prepared once per seed (a mechanics-only scene,
# prepare.toml.in, 10,000 spheres, radius expansion with density scaling) and its drying SWCC is computed on
# that snapshot in every reading of READINGS (docs/platform-study.md):
#   platform             the paper's platform: [bridges] network = "contacts", [fusion] angle_rule =
#                        "yade-id-order", [packing] numbering = "largest-first" (Yade's makeCloud with num > 0
#                        draws radii in decreasing order, so the largest sphere has the lowest id), MaxMe auto
#   platform-generation  the same, numbering = "generation"   (numbering band member)
#   platform-shuffled    the same, numbering = "shuffled"     (numbering band member)
#   platform-m8          the same as platform, MaxMe 8        (MaxMe sensitivity)
#   platform-mK          the same as platform, MaxMe K (any whole K >= 1; the cases' MaxMe band runs K = 4, 6,
#                        8, 12, 16 around the automatic 6.3-17.4 of the paper's samples)
#   platform-toroidal    the same as platform, toroidal law   (the cheap alternative to the table)
#   physical             wetdem's physics: within-rupture network, own angles, generation order, MaxMe auto
#   physical-m8          the same, MaxMe 8                    (MaxMe sensitivity; physical-mK likewise)
#   physical-toroidal-m8 the same, toroidal law, MaxMe 8      (= cases/psd-study's scenes on seed 1)
# Bridge law `table`: one table (OUT/bridge-table.h5, named relative to each scene) from the exact
# Young-Laplace law (`wetdem bridge-table`, ratio 1-12, the default r Su / gamma range 1e-3 - 1e6) shared by
# every run, as Yade's tables come from Young-Laplace.
#   sh study.sh WETDEM OUT SAMPLES [work=DIR] [seeds="1 2 3"] [readings="..."] [count=10000] [key=psd]
# (environment: WETDEM_STUDY_SEEDS overrides seeds=, WETDEM_STUDY_WORK overrides work=, WETDEM_STUDY_SAMPLES
# keeps only the samples it names, WETDEM_STUDY_EXISTING=1 prepares nothing: a sample and seed without its
# snapshot is skipped with a message, its readings are reported missing by the case)
# Resumable: a snapshot or a reading whose scene is unchanged and whose run finished is kept (a killed
# reading continues with `wetdem run --resume`; a killed preparation starts again). Writes, in WORK (and the
# CSV files also in OUT):
#   <sample>-s<seed>/prepare.{toml,h5}, <sample>-s<seed>/<reading>.{toml,csv,h5,timing.json,cpu}
#   vg-<reading>-s<seed>.csv   the van Genuchten fit (cases/scripts/vg_table.sh) of every sample done,
#                              saturated and residual fitted (as every wetdem case)
#   vg-<reading>-s<seed>-fit-sr.csv  the same with eq. (14) read as Theta = Sr (saturated 1, residual 0)
#   study.csv                  every (sample, seed, reading, fit), keyed by member = <sample>/<reading>/
#                              s<seed>/<fit>: the fit, porosity, bridges and Sr at the first suction,
#                              preparation CPU s, the reading's CPU s
#   band-<group>[-fit-sr].csv  per sample, over the group's members (every seed run): mean, sample sd
#                              (n - 1), min and max of alpha, n, R^2, air entry, porosity and of the bridges and
#                              Sr at the first suction, and the member count. Groups: each reading alone (its
#                              seeds), platform-numbering = platform, platform-generation and
#                              platform-shuffled (the emulation's band over seeds and numberings), and, when
#                              the readings hold platform-mK with K other than 8, platform-maxme = platform
#                              and every platform-mK read (the emulation's MaxMe band over seeds and MaxMe)
set -eu
wetdem=$1
out=$2
samples=$3
shift 3
seeds="1 2 3"
readings="platform physical platform-generation platform-shuffled platform-m8 physical-m8 platform-toroidal physical-toroidal-m8"
count=10000
key=psd
work=""
for arg in "$@"; do
  case "$arg" in
    work=*) work=${arg#work=} ;;
    seeds=*) seeds=${arg#seeds=} ;;
    readings=*) readings=${arg#readings=} ;;
    count=*) count=${arg#count=} ;;
    key=*) key=${arg#key=} ;;
    *) echo "study.sh: unknown argument '$arg' (work=, seeds=, readings=, count=, key=)" >&2; exit 2 ;;
  esac
done
# A shorter run of a case (e.g. seed 1 only, on a busy machine): WETDEM_STUDY_SEEDS="1" wetdem verify --case
# NAME. The comparisons of the seeds left out then report their result files missing (the case fails).
seeds=${WETDEM_STUDY_SEEDS:-$seeds}
# The work folder keeps the snapshots and runs between invocations (`wetdem verify` empties a case's output
# folder before its run step): WORK (work=, or $WETDEM_STUDY_WORK), default OUT itself. The tables and every
# curve (CSV) are copied into OUT at the end.
result_dir=$out
out=${WETDEM_STUDY_WORK:-${work:-$out}}
here=$(cd "$(dirname "$0")" && pwd)
scripts=$here/../scripts
mkdir -p "$out"
table="$out/bridge-table.h5"

# timed LOG CMD...: run CMD, append "user+system CPU seconds" to LOG (GNU time when present).
timed() {
  log=$1
  shift
  if [ -x /usr/bin/time ]; then
    /usr/bin/time -f "%U %S %e" -o "$log.tmp" "$@"
    awk '{ printf "cpu_s %.2f wall_s %.2f\n", $1 + $2, $3 }' "$log.tmp" >>"$log"
    rm -f "$log.tmp"
  else
    "$@"
  fi
}

# sample_field NAME FIELD [DEFAULT]: a field of SAMPLES (header: name,d_min_mm,d_max_mm,a,b,
# generation_friction_deg,suction_min_kPa,suction_max_kPa and optionally confining_stress_kPa (default 10),
# consolidate_kPa (the stresses after the expansion, ';' between them; default none); '#' comments). DEFAULT
# when the column is absent or the cell empty.
sample_field() {
  awk -F, -v s="$1" -v f="$2" -v d="${3:-}" '/^#/ { next } !h { for (i = 1; i <= NF; i++) c[$i] = i; h = 1; next }
    $1 == s { v = (f in c) ? $c[f] : ""; print (v == "" ? d : v); found = 1 } END { if (!found) exit 1 }' "$samples"
}
# The samples in SAMPLES' order; $WETDEM_STUDY_SAMPLES (names, blanks between) keeps only those.
sample_names() {
  awk -F, -v keep=" ${WETDEM_STUDY_SAMPLES:-} " '/^#/ { next } !h { h = 1; next }
    NF && (keep == "  " || index(keep, " " $1 " ")) { print $1 }' "$samples"
}

# keep_or_write FILE.new FILE: FILE is kept when equal to FILE.new (its runs stay valid); 0 when kept.
keep_or_write() {
  if cmp -s "$1" "$2"; then
    rm -f "$1"
    return 0
  fi
  mv "$1" "$2"
  return 1
}

prepare() { # DIR SAMPLE SEED
  sed -e "s|@NAME@|prepare|" -e "s|@SEED@|$3|" -e "s|@COUNT@|$count|" \
    -e "s|@D_MIN@|$(sample_field "$2" d_min_mm)|" -e "s|@D_MAX@|$(sample_field "$2" d_max_mm)|" \
    -e "s|@A@|$(sample_field "$2" a)|" -e "s|@B@|$(sample_field "$2" b)|" \
    -e "s|@FRICTION@|$(sample_field "$2" generation_friction_deg)|" \
    -e "s|@CONFINING@|$(sample_field "$2" confining_stress_kPa 10)|" \
    -e "s|@CONSOLIDATE@|$(sample_field "$2" consolidate_kPa | sed 's/;/, /g')|" "$here/prepare.toml.in" >"$1/prepare.toml.new"
  sed -i '/^consolidate_kPa = \[\]$/d' "$1/prepare.toml.new"
  if keep_or_write "$1/prepare.toml.new" "$1/prepare.toml" && [ -f "$1/prepare.h5" ]; then return 0; fi
  rm -f "$1/prepare.h5" "$1/prepare.cpu"
  echo "study.sh: preparing $1 ($count spheres)" >&2
  timed "$1/prepare.cpu" "$wetdem" run "$1/prepare.toml" --out "$1" --quiet --timing "$1/prepare.timing.json" >/dev/null
}

# max_me_of READING PREFIX: true when READING is PREFIX followed by a whole number >= 1 (MaxMe), else exits 2.
max_me_of() {
  case "${1#$2}" in
    '' | *[!0-9]* | 0*) echo "study.sh: reading '$1': MaxMe must be a whole number >= 1 after '$2'" >&2; exit 2 ;;
  esac
}

# reading_keys READING: law network angle_rule numbering max_me
reading_keys() {
  case "$1" in
    platform) echo "table contacts yade-id-order largest-first auto" ;;
    platform-generation) echo "table contacts yade-id-order generation auto" ;;
    platform-shuffled) echo "table contacts yade-id-order shuffled auto" ;;
    platform-m*) max_me_of "$1" platform-m && echo "table contacts yade-id-order largest-first ${1#platform-m}" ;;
    platform-toroidal) echo "toroidal contacts yade-id-order largest-first auto" ;;
    physical) echo "table within-rupture own generation auto" ;;
    physical-m*) max_me_of "$1" physical-m && echo "table within-rupture own generation ${1#physical-m}" ;;
    physical-toroidal-m8) echo "toroidal within-rupture own generation 8" ;;
    *) echo "study.sh: unknown reading '$1'" >&2; exit 2 ;;
  esac
}

run_reading() { # DIR SAMPLE SEED READING
  set -- "$1" "$2" "$3" "$4" $(reading_keys "$4")
  max_me=$9
  [ "$max_me" = auto ] && max_me='"auto"'
  sed -e "s|@NAME@|$4|" -e "s|@SEED@|$3|" -e "s|@LAW@|$5|" -e "s|@TABLE@|../bridge-table.h5|" -e "s|@NETWORK@|$6|" \
    -e "s|@ANGLE_RULE@|$7|" -e "s|@NUMBERING@|$8|" -e "s|@MAX_ME@|$max_me|" \
    -e "s|@SUCTION_MIN@|$(sample_field "$2" suction_min_kPa)|" -e "s|@SUCTION_MAX@|$(sample_field "$2" suction_max_kPa)|" \
    "$here/reading.toml.in" >"$1/$4.toml.new"
  [ "$5" = table ] || sed -i '/^table_file/d' "$1/$4.toml.new"
  if keep_or_write "$1/$4.toml.new" "$1/$4.toml" && [ -f "$1/$4.csv" ] && [ ! -f "$1/$4.restart.h5" ]; then
    return 0
  fi
  if [ -f "$1/$4.restart.h5" ]; then
    timed "$1/$4.cpu" "$wetdem" run "$1/$4.toml" --resume "$1" --quiet >/dev/null
  else
    rm -f "$1/$4.csv" "$1/$4.h5" "$1/$4.cpu"
    timed "$1/$4.cpu" "$wetdem" run "$1/$4.toml" --out "$1" --quiet --timing "$1/$4.timing.json" >/dev/null
  fi
}

not_run=""
[ -f "$table" ] || "$wetdem" bridge-table --out "$table" --ratio-max 12 --ratio-nodes 27 >/dev/null
for seed in $seeds; do
  for s in $(sample_names); do
    dir="$out/$s-s$seed"
    if [ -n "${WETDEM_STUDY_EXISTING:-}" ] && [ ! -f "$dir/prepare.h5" ]; then
      echo "study.sh: $dir has no snapshot: skipped (WETDEM_STUDY_EXISTING)" >&2
      not_run="$not_run $s-s$seed"
      continue
    fi
    mkdir -p "$dir"
    prepare "$dir" "$s" "$seed"
    for r in $readings; do
      run_reading "$dir" "$s" "$seed" "$r"
    done
  done
done

# The fits and the tables: every (sample, seed, reading) whose curve is there.
first_row() { # CSV COLUMN: the column's value on the first data row
  awk -F, -v c="$2" '/^#/ { next } !h { for (i = 1; i <= NF; i++) if ($i == c) k = i; h = 1; next }
    { print (k ? $k : "nan"); exit }' "$1"
}
cpu_of() { [ -f "$1" ] && awk '{ s += $2 } END { printf "%.1f", s }' "$1" || echo nan; }
# fit_suffix FIT, fit_options FIT: the two readings of the fit (free: saturated and residual fitted, as every
# wetdem case; sr: eq. (14) with Theta = Sr, i.e. saturated 1 and residual 0 held).
fit_suffix() { [ "$1" = sr ] && echo "-fit-sr" || echo ""; }
fit_options() { [ "$1" = sr ] && echo "--fix-saturated 1 --fix-residual 0" || echo ""; }
{
  echo "# seeds: $seeds (column seed; every reading of each sample and seed: column reading)"
  echo "# not run:${not_run:- none} (samples and seeds without a snapshot, skipped under WETDEM_STUDY_EXISTING)"
} >"$out/study.csv.new"
echo "member,$key,seed,reading,fit,alpha_per_cm,n,r_squared,air_entry_kPa,saturated,residual,porosity,bridges_first,saturation_first,prepare_cpu_s,reading_cpu_s" >>"$out/study.csv.new"
for seed in $seeds; do
  for r in $readings; do
    args=""
    for s in $(sample_names); do
      [ -f "$out/$s-s$seed/$r.csv" ] && [ ! -f "$out/$s-s$seed/$r.restart.h5" ] && args="$args $s=$out/$s-s$seed/$r.csv"
    done
    [ -n "$args" ] || continue
    for fit in free sr; do
      vg="$out/vg-$r-s$seed$(fit_suffix $fit).csv"
      # shellcheck disable=SC2086
      sh "$scripts/vg_table.sh" "$wetdem" "$vg" --key="$key" --fit="$(fit_options $fit)" $args
      awk -F, -v seed="$seed" -v r="$r" -v fit="$fit" \
        'NR > 1 { print $1 "," seed "," r "," fit "," $2 "," $3 "," $4 "," $5 "," $6 "," $7 }' "$vg" |
        while IFS=, read -r s rest; do
          d="$out/$s-s$seed"
          echo "$s/$r/s$seed/$fit,$s,${rest},$(first_row "$d/$r.csv" porosity),$(first_row "$d/$r.csv" bridges),$(first_row "$d/$r.csv" saturation),$(cpu_of "$d/prepare.cpu"),$(cpu_of "$d/$r.cpu")"
        done >>"$out/study.csv.new"
    done
  done
done
mv "$out/study.csv.new" "$out/study.csv"

band() { # GROUP FIT READINGS...: band-GROUP[-fit-sr].csv from study.csv (columns: member, key, seed, reading,
  # fit, alpha_per_cm, n, r_squared, air_entry_kPa, saturated, residual, porosity, bridges_first,
  # saturation_first, ...)
  group=$1
  fit=$2
  shift 2
  awk -F, -v key="$key" -v fit="$fit" -v list=" $* " -v group="$group" -v seeds="$seeds" '
    BEGIN { nq = split("alpha_per_cm n r_squared air_entry_kPa porosity bridges_first saturation_first", q, " ")
      split("6 7 8 9 12 13 14", col, " ") }
    /^#/ { next }
    !h { h = 1; next }
    $5 == fit && index(list, " " $4 " ") {
      s = $2; if (!(s in n)) order[++m] = s
      k = ++n[s]; for (j = 1; j <= nq; j++) v[s, j, k] = $(col[j]) + 0 }
    END {
      print "# band " group " (study.sh): per " key ", over the members (readings" list "x seeds " seeds \
        "): <q>_mean, <q>_sd (sample, n - 1; 0 for one member), <q>_min, <q>_max; fit " \
        (fit == "sr" ? "Theta = Sr (saturated 1, residual 0 held)" : "free (saturated and residual fitted)")
      h = key; for (j = 1; j <= nq; j++) h = h "," q[j] "_mean," q[j] "_sd," q[j] "_min," q[j] "_max"
      print h ",members"
      for (i = 1; i <= m; i++) { s = order[i]; line = s
        for (j = 1; j <= nq; j++) {
          mean = 0; lo = hi = v[s, j, 1]
          for (k = 1; k <= n[s]; k++) { x = v[s, j, k]; mean += x; if (x < lo) lo = x; if (x > hi) hi = x }
          mean /= n[s]; ss = 0
          for (k = 1; k <= n[s]; k++) ss += (v[s, j, k] - mean) ^ 2
          sd = n[s] > 1 ? sqrt(ss / (n[s] - 1)) : 0
          line = line "," sprintf("%.10g,%.10g,%.10g,%.10g", mean, sd, lo, hi) }
        print line "," n[s] } }' "$out/study.csv" >"$out/band-$group$(fit_suffix "$fit").csv.new"
  mv "$out/band-$group$(fit_suffix "$fit").csv.new" "$out/band-$group$(fit_suffix "$fit").csv"
}
maxme_band=""
for r in $readings; do
  case "$r" in platform-m8) ;; platform-m[0-9]*) maxme_band="$maxme_band $r" ;; esac
done
for fit in free sr; do
  band platform-numbering "$fit" platform platform-generation platform-shuffled
  # shellcheck disable=SC2086
  [ -z "$maxme_band" ] || band platform-maxme "$fit" platform platform-m8 $maxme_band
  for r in $readings; do
    band "$r" "$fit" "$r"
  done
done

# Into OUT: the tables and the curves (the snapshots and .h5 files stay in WORK).
if [ "$result_dir" != "$out" ]; then
  mkdir -p "$result_dir"
  cp "$out"/*.csv "$result_dir"/
  for d in "$out"/*-s*/; do
    name=$(basename "$d")
    mkdir -p "$result_dir/$name"
    cp "$d"*.csv "$result_dir/$name"/ 2>/dev/null || true
  done
fi

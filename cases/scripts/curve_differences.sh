#!/bin/sh
# The largest differences of several SWCC runs from a base run on the same suction steps, one CSV row per run:
#   name, max |dSr| and the suction (Pa) where it occurs, max |d sigma_s| (Pa) and its suction, max |dMe|.
# Usage: curve_differences.sh OUT.csv BASE.csv NAME=RUN.csv [NAME=RUN.csv ...]. Columns are found by name
# (saturation, suction_stress_Pa, mean_fusion_number; '#' lines skipped); exits 1 when the runs do not share
# the base's suction steps (relative 1e-12; the pairing is paired_curves.awk). Used by fusion-variants-random.
set -eu
here=$(dirname "$0")
out=$1
base=$2
shift 2
tmp="$out.tmp"
echo "run,max_abs_saturation_diff,at_suction_Pa,max_abs_suction_stress_diff_Pa,stress_at_suction_Pa,max_abs_mean_fusion_number_diff" > "$tmp"
for arg in "$@"; do
  name=${arg%%=*}
  file=${arg#*=}
  awk -F, -v base_name="the base" -v name="$name" "$(cat "$here/paired_curves.awk")"'
    function paired(row,   d) {
      d = abs($cr - r[row]); if (d > dr) { dr = d; sr = $cs }
      d = abs($ct - t[row]); if (d > dt) { dt = d; st = $cs }
      d = abs($cm - m[row]); if (d > dm) dm = d }
    END { printf "%s,%.17g,%.17g,%.17g,%.17g,%.17g\n", name, dr + 0, sr + 0, dt + 0, st + 0, dm + 0 }
  ' "$base" "$file" >> "$tmp"
done
mv "$tmp" "$out"

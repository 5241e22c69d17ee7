#!/bin/sh
# The convergence of one packing's regularised-rule curves to its paper-variant curve as the band halves: one
# CSV row per band with the largest and the mean |dSr| and |d sigma_s| (Pa) over the suction steps and the mean
# |dMe| (OUT.csv); and the observed orders log2(e(2b) / e(b)) of the mean errors against the next wider band,
# one row per band where both errors are nonzero (OUT-orders.csv, beside it). Columns found by name ('#' lines
# skipped); exits 1 when a run does not share the paper run's suction steps (relative 1e-12; the pairing is
# PAIRED_AWK, cases/scripts/paired_curves.awk: given by path, since a seed-ensemble member runs a copy of this
# case folder without its neighbours).
# Usage: convergence.sh PAIRED_AWK OUT.csv PAPER.csv BAND_DEG=SMOOTH.csv ... (bands from the widest, each half
# the last)
set -eu
paired_awk=$1
out=$2
paper=$3
shift 3
[ -r "$paired_awk" ] || { echo "convergence.sh: cannot read $paired_awk (cases/scripts/paired_curves.awk)" >&2; exit 2; }
tmp="$out.tmp"
orders="${out%.csv}-orders.csv"
echo "band_deg,sr_max_abs,sr_mean_abs,suction_stress_max_abs_Pa,suction_stress_mean_abs_Pa,mean_fusion_number_mean_abs" >"$tmp"
echo "band_deg,sr_order,suction_stress_order" >"$orders.tmp"
prev_sr="" prev_ss=""
for arg in "$@"; do
  band=${arg%%=*}
  file=${arg#*=}
  row=$(awk -F, -v base_name="the paper run" -v band="$band" -v psr="$prev_sr" -v pss="$prev_ss" \
    "$(cat "$paired_awk")"'
    function order(wide, e) { return (wide != "" && wide > 0 && e > 0) ? sprintf("%.6g", log(wide / e) / log(2)) : "" }
    function paired(row,   d) {
      d = abs($cr - r[row]); if (d > dr) dr = d; sumr += d
      d = abs($ct - t[row]); if (d > dt) dt = d; sumt += d
      summ += abs($cm - m[row]) }
    END { mr = sumr / nr; mt = sumt / nr
      printf "%s,%.17g,%.17g,%.17g,%.17g,%.17g|%s,%s,%s|%.17g|%.17g\n", band, dr + 0, mr, dt + 0, mt, summ / nr,
        band, order(psr, mr), order(pss, mt), mr, mt }
  ' "$paper" "$file")
  echo "${row%%|*}" >>"$tmp"
  rest=${row#*|}
  order_row=${rest%%|*}
  case $order_row in *,, | *, | *,,*) ;; *) echo "$order_row" >>"$orders.tmp" ;; esac
  rest=${rest#*|}
  prev_sr=${rest%%|*}
  prev_ss=${rest#*|}
done
mv "$tmp" "$out"
mv "$orders.tmp" "$orders"

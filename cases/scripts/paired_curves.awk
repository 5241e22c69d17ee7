# Pairs the rows of two SWCC CSV files on the same suction steps, for the scripts that compare curves
# (curve_differences.sh, fusion-smooth-convergence/convergence.sh), which run it as the first part of their
# program text (POSIX awk has no -e): awk -F, -v base_name="the base" "$(cat paired_curves.awk)"'...' BASE RUN
# Columns are found by name (suction_Pa, saturation, suction_stress_Pa, mean_fusion_number; '#' lines
# skipped). The base's values are kept in s[], r[], t[], m[] (suction, saturation, suction stress, mean fusion
# number); for each row of the run, paired(row) is called with $cs, $cr, $ct, $cm its columns. Exits 1 when
# the run does not share the base's suction steps (relative 1e-12) or has another number of rows; the
# caller's END runs after this one's checks.
function col(want,   i) { for (i = 1; i <= NF; i++) if ($i == want) return i; return 0 }
function abs(x) { return x < 0 ? -x : x }
FNR == 1 { file++; header = 1; row = 0 }
/^#/ { next }
header { header = 0; cs = col("suction_Pa"); cr = col("saturation"); ct = col("suction_stress_Pa")
  cm = col("mean_fusion_number")
  if (!cs || !cr || !ct || !cm) { print FILENAME ": a column is missing" > "/dev/stderr"; bad = 1; exit 1 }
  next }
file == 1 { row++; s[row] = $cs; r[row] = $cr; t[row] = $ct; m[row] = $cm; nb = row; next }
{ row++
  if (row > nb || abs($cs - s[row]) > 1e-12 * s[row]) {
    print FILENAME ": suction steps differ from " base_name " at row " row > "/dev/stderr"; bad = 1; exit 1 }
  paired(row); nr = row }
END { if (bad) exit 1
  if (nr != nb) { print "row count differs from " base_name > "/dev/stderr"; exit 1 } }

#!/bin/sh
# Where Sr jumps on a suction-controlled curve: the bracket [highest flooded suction, lowest pendular suction]
# between two consecutive steps of a `wetdem run` CSV (a row is flooded when saturation = 1), and its geometric
# mean as the critical suction. Usage: critical_suction.sh OUT.csv PACKING=RUN.csv [PACKING=RUN.csv ...]
# Fails (exit 1) when a curve has no flooded or no pendular step, or more than one jump (then no single
# critical suction exists and the scan must be widened or refined, never silently read).
set -eu
. "$(dirname "$0")/../scripts/named_rows.sh"
row() { # row PACKING RUN.csv
  packing=$1
  file=$2
  awk -F, -v packing="$packing" -v file="$file" '
    BEGIN { n = 0 }
    /^#/ { next }
    !header { for (i = 1; i <= NF; ++i) col[$i] = i; header = 1; next }
    { su[n] = $col["suction_Pa"] + 0; sr[n] = $col["saturation"] + 0; ++n }
    END {
      if (!("suction_Pa" in col) || !("saturation" in col)) { print file ": no suction_Pa/saturation column" > "/dev/stderr"; exit 1 }
      # sort by suction (a wetting path is written from the highest suction down)
      for (i = 1; i < n; ++i) for (j = i; j > 0 && su[j - 1] > su[j]; --j) {
        t = su[j]; su[j] = su[j - 1]; su[j - 1] = t; t = sr[j]; sr[j] = sr[j - 1]; sr[j - 1] = t }
      jumps = 0
      for (i = 1; i < n; ++i) if ((sr[i - 1] == 1) != (sr[i] == 1)) { ++jumps; lo = su[i - 1]; hi = su[i] }
      if (jumps != 1 || sr[0] != 1) {
        print file ": " jumps " flood/pendular transitions (need exactly one, flooded below it): widen or refine the scan" > "/dev/stderr"; exit 1 }
      printf "%s,%.17g,%.17g,%.17g,%.6g\n", packing, sqrt(lo * hi), lo, hi, hi / lo - 1
    }' "$file"
}
out=$1
shift
named_rows "$out" "packing,critical_suction_Pa,bracket_low_Pa,bracket_high_Pa,relative_bracket_width" row "$@"

#!/bin/sh
# The paper's own van Genuchten curve of a Table 1 or Table 2 row, for the figures beside ours (plots never
# gate): Wang & Li (2015) eq. (14), Theta = [1 / (1 + (alpha psi)^n)]^(1 - 1/n), with the printed alpha
# (1/cm of water head; 98.0665 Pa per cm as model/hydraulics/head_units.hpp) and n of the reference's first
# row, at 201 log-spaced suctions over the positive suctions of RESULT.csv (its suction_Pa column). Theta is
# the effective saturation: the paper prints no residual or saturated value, so the curve is drawn as
# Sr = Theta (residual 0, saturated 1), which the figure's series title says.
# Usage: vg_paper_curve.sh REFERENCE.csv RESULT.csv OUT.csv
set -eu
ref=$1
result=$2
out=$3
tmp="$out.tmp"
awk -F, -v ref="$ref" -v result="$result" '
  /^#/ { next }
  !(FILENAME in header) { delete col; for (i = 1; i <= NF; ++i) col[$i] = i; header[FILENAME] = 1; next }
  FILENAME == ref && !have { alpha = $col["alpha_per_cm"] / 98.0665; n = $col["n"] + 0; have = 1; next }
  FILENAME == result && ("suction_Pa" in col) {
    s = $col["suction_Pa"] + 0
    if (s > 0 && (lo == "" || s < lo)) lo = s
    if (s > 0 && (hi == "" || s > hi)) hi = s
  }
  END {
    if (!have || alpha <= 0 || n <= 1) { print ref ": needs a row with alpha_per_cm > 0 and n > 1" > "/dev/stderr"; exit 1 }
    if (lo == "" || hi <= lo) { print result ": needs two positive suctions in suction_Pa" > "/dev/stderr"; exit 1 }
    printf "# Wang & Li (2015) eq. (14), alpha = %.6g 1/cm, n = %.6g (from %s), over the suctions of %s\n", alpha * 98.0665, n, ref, result
    print "suction_Pa,effective_saturation"
    m = 1 - 1 / n
    for (i = 0; i < 201; ++i) {
      s = lo * exp(log(hi / lo) * i / 200)
      printf "%.17g,%.17g\n", s, (1 / (1 + (alpha * s) ^ n)) ^ m
    }
  }' "$ref" "$result" > "$tmp"
mv "$tmp" "$out"

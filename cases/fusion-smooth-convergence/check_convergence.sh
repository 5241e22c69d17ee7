#!/bin/sh
# The convergence gate of fusion-smooth-convergence: exits 1 (with the violations on stderr) unless
#   - random packing (RANDOM.csv, convergence.sh's table): the largest and the mean |dSr| and |d sigma_s|
#     fall strictly with every halving of the band (an observed order > 0 at every band);
#   - lattices (LATTICE.csv ...): every error is exactly 0 at the bands <= EXACT_DEG (there the band is
#     narrower than twice the smallest cap margin of the suction grid: m_eff = m, the paper's numbers to the bit).
# Usage: check_convergence.sh EXACT_DEG RANDOM.csv LATTICE.csv ...
set -eu
exact=$1
random=$2
shift 2
awk -F, 'FNR == 1 { next }
  { for (c = 2; c <= 5; c++) { if (NR > 2 && !($c < prev[c])) { printf "%s: band %s deg: column %d = %s does not fall below %s (band %s)\n", FILENAME, $1, c, $c, prev[c], pband > "/dev/stderr"; bad = 1 } prev[c] = $c }
    pband = $1 }
  END { exit bad }' "$random"
for lattice in "$@"; do
  awk -F, -v exact="$exact" 'FNR == 1 { next }
    $1 <= exact + 0 { for (c = 2; c <= 6; c++) if ($c != 0) { printf "%s: band %s deg: column %d = %s, not 0\n", FILENAME, $1, c, $c > "/dev/stderr"; bad = 1 }; n++ }
    END { if (!n) { print FILENAME ": no band <= " exact > "/dev/stderr"; bad = 1 }; exit bad }' "$lattice"
done
echo "fusion-smooth-convergence: converges (random: errors fall with every halving; lattices: exact at bands <= $exact deg)"

#!/bin/sh
# Checks of `wetdem plot` and `wetdem fit --curve` that look into the files they write (POSIX sh + awk).
#   check_outputs.sh svg FILE LEGEND     FILE is an SVG document whose text holds LEGEND
#   check_outputs.sh png FILE            FILE starts with the PNG signature
#   check_outputs.sh curve FILE DATA N   FILE: N rows of suction_Pa,suction_kPa,<water>,effective_saturation,
#                                        suctions log-spaced from DATA's smallest positive suction_Pa to its
#                                        largest (rel 1e-12), suction_kPa = suction_Pa / 1000, the water and Se
#                                        non-increasing (every VG/BC/FX curve drains monotonically), Se in [0, 1]
set -eu
fail() { echo "check_outputs: $*" >&2; exit 1; }
case "$1" in
svg)
  [ -s "$2" ] || fail "$2 missing or empty"
  grep -q '<svg' "$2" || fail "$2 is not SVG"
  grep -q "$3" "$2" || fail "$2 has no legend entry '$3'"
  grep -q '<path' "$2" || fail "$2 draws no path"
  ;;
png)
  [ -s "$2" ] || fail "$2 missing or empty"
  sig=$(od -An -tx1 -N8 "$2" | tr -d ' \n')
  [ "$sig" = "89504e470d0a1a0a" ] || fail "$2 does not start with the PNG signature ($sig)"
  ;;
curve)
  range=$(awk -F, '/^#/ {next} !h {for (i = 1; i <= NF; i++) if ($i == "suction_Pa") c = i; h = 1; next}
    $c > 0 { if (lo == "" || $c < lo) lo = $c; if ($c > hi) hi = $c } END { printf "%.17g %.17g", lo, hi }' "$3")
  awk -F, -v range="$range" -v n="$4" '
    function abs(x) { return x < 0 ? -x : x }
    BEGIN { split(range, r, " "); lo = r[1]; hi = r[2] }
    /^#/ { next }
    !h { if ($1 != "suction_Pa" || $2 != "suction_kPa" || $4 != "effective_saturation") { print "header: " $0; bad = 1 } h = 1; next }
    { k++
      want = lo * exp(log(hi / lo) * (k - 1) / (n - 1))
      if (abs($1 - want) > 1e-12 * want) { print "row " k ": suction " $1 ", expected " want; bad = 1 }
      if (abs($2 - $1 / 1000) > 1e-15 * $1) { print "row " k ": suction_kPa " $2 " != suction_Pa / 1000"; bad = 1 }
      if ($4 < 0 || $4 > 1) { print "row " k ": Se " $4 " outside [0, 1]"; bad = 1 }
      if (k > 1 && ($3 > w + 1e-15 || $4 > se + 1e-15)) { print "row " k ": curve rises"; bad = 1 }
      w = $3; se = $4 }
    END { if (k != n) { print k " rows, expected " n; bad = 1 } exit bad }' "$2" || fail "$2: see above"
  ;;
*) fail "unknown check $1" ;;
esac

#!/bin/sh
# csv_columns.sh IN OUT COLUMNS: OUT = the columns of IN named in COLUMNS (comma-separated, in that order),
# cells as written, '#' lines dropped. For a case that compares a result with another case's golden run,
# so that `wetdem reference update` finds that golden unchanged and never rewrites it with columns the other
# case does not write (cases/psd-study-paper-size). Fails naming a column that IN lacks.
set -eu
awk -F, -v want="$3" -v in_file="$1" '
  /^#/ { next }
  !h { n = split(want, w, ","); for (i = 1; i <= NF; i++) c[$i] = i
       for (j = 1; j <= n; j++) if (!(w[j] in c)) { print in_file ": no column " w[j] > "/dev/stderr"; exit 2 }
       h = 1 }
  { line = $(c[w[1]]); for (j = 2; j <= n; j++) line = line "," $(c[w[j]]); print line }' "$1" >"$2.tmp"
mv "$2.tmp" "$2"

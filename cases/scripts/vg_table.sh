#!/bin/sh
# The van Genuchten fit (`wetdem fit --model vg`, m = 1 - 1/n as the paper's RETC) of each SWCC, as one CSV row
# per curve in the units of the paper's Table 1: alpha in 1/cm of water head (98.0665 Pa per cm,
# model/hydraulics/head_units.hpp), n, R^2, and the air entry 1/alpha in kPa.
# Usage: vg_table.sh WETDEM OUT.csv [--key=COLUMN] NAME=SWCC.csv [NAME=SWCC.csv ...]. The first column (the
# comparison key) is named COLUMN, default psd. Exits 1 when a fit fails. Shared by the cases that fit SWCCs.
set -eu
wetdem=$1
out=$2
shift 2
key=psd
case "${1:-}" in
  --key=*) key=${1#--key=}; shift ;;
esac
. "$(dirname "$0")/named_rows.sh"
row() { # row NAME SWCC.csv
  name=$1
  "$wetdem" fit "$2" --model vg --json > "$out.fit.json" || return
  awk -v name="$name" '
    /"parameters": \{/ { inside = 1; next }
    inside && /\}/ { inside = 0 }
    { line = $0; gsub(/[ ",]/, "", line); split(line, kv, ":") }
    inside && kv[1] == "alpha" { alpha = kv[2] + 0 }
    inside && kv[1] == "n" { n = kv[2] + 0 }
    inside && kv[1] == "saturated" { sat = kv[2] + 0 }
    inside && kv[1] == "residual" { res = kv[2] + 0 }
    !inside && kv[1] == "r_squared" { r2 = kv[2] + 0 }
    !inside && kv[1] == "converged" { ok = kv[2] }
    END {
      if (ok != "true" || alpha <= 0) { print name ": the van Genuchten fit did not converge" > "/dev/stderr"; exit 1 }
      printf "%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", name, alpha * 98.0665, n, r2, 1e-3 / alpha, sat, res
    }' "$out.fit.json"
}
status=0
named_rows "$out" "$key,alpha_per_cm,n,r_squared,air_entry_kPa,saturated,residual" row "$@" || status=$?
rm -f "$out.fit.json"
exit "$status"

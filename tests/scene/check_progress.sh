#!/usr/bin/env bash
# `wetdem run --progress` (issue #18): with a report at every equilibrium check (--progress-interval 0) the
# files are the same as a --quiet run's (the CSV byte for byte, the .h5 value for value with h5diff where
# installed), the reports name each phase with its step, criterion -> target and ETA, and a stderr that is
# not a terminal gets plain lines, never a carriage return, also with --progress bar.
# usage: check_progress.sh WETDEM SCENE WORKDIR
set -euo pipefail
wetdem=$1 scene=$2 work=$3
name=$(basename "$scene" .toml)
rm -rf "$work" && mkdir -p "$work"
"$wetdem" run "$scene" --out "$work/quiet" --quiet >/dev/null 2>"$work/quiet.err"
"$wetdem" run "$scene" --out "$work/lines" --progress lines --progress-interval 0 >/dev/null 2>"$work/lines.err"
"$wetdem" run "$scene" --out "$work/bar" --progress bar --progress-interval 0 >/dev/null 2>"$work/bar.err"
status=0
for mode in lines bar; do
  if ! cmp -s "$work/quiet/$name.csv" "$work/$mode/$name.csv"; then
    echo "FAIL: $mode: $name.csv differs from the --quiet run's"; status=1
  fi
  if command -v h5diff >/dev/null && ! h5diff -q "$work/quiet/$name.h5" "$work/$mode/$name.h5"; then
    echo "FAIL: $mode: $name.h5 differs from the --quiet run's (h5diff)"; status=1
  fi
  if grep -q $'\r' "$work/$mode.err"; then echo "FAIL: $mode: a carriage return on a non-terminal"; status=1; fi
done
if [[ -s "$work/quiet.err" ]]; then echo "FAIL: --quiet printed on stderr: $(head -2 "$work/quiet.err")"; status=1; fi
for phase in "radius expansion" "consolidation 1/1 \(20 kPa\)" "relaxation 1/2 \(2 kPa\)" "relaxation 2/2 \(10 kPa\)"; do
  if ! grep -Eq "^$phase: step [0-9]+/[0-9]+, (unbalanced force|kinetic ratio|stress error) [0-9.e+-]+ -> [0-9.e+-]+, ETA " "$work/lines.err"; then
    echo "FAIL: no progress line of '$phase'"; status=1
  fi
done
echo "$(grep -c ', ETA ' "$work/lines.err") progress lines; first: $(grep -m1 ', ETA ' "$work/lines.err")"
exit $status

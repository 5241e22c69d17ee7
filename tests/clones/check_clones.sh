#!/usr/bin/env bash
# check_clones.sh LIBRARY MODEL_DIR NM PROCESSOR SYSTEM (tests/clones/CMakeLists.txt): each function that a
# model source defines after WETDEM_CLONES_* must have a baseline clone in LIBRARY (GCC names it
# <symbol>.default, Clang <symbol>.default.<n>). Exit 0 if all have, 1 naming those that have not, 77 (skip)
# where the macros are empty or nm is missing.
set -euo pipefail
lib=$1 model=$2 nm=$3 processor=$4 system=$5
if [[ "$processor" != x86_64 || "$system" != Linux ]]; then
  echo "skipped: target clones are built on x86-64 Linux only (here $processor $system)"; exit 77
fi
if [[ -z "$nm" || ! -x "$nm" ]]; then echo "skipped: no nm"; exit 77; fi
# The marked definitions: the macro, a return type, the function's name, its parameters.
mapfile -t names < <(grep -rhoE --include='*.cpp' \
  '^WETDEM_CLONES_[A-Z0-9_]+ +[A-Za-z_][A-Za-z0-9_:<>]* +[A-Za-z_][A-Za-z0-9_]*\(' "$model" |
  sed -E 's/\($//; s/.* //' | sort -u)
if (( ${#names[@]} < 10 )); then
  echo "FAIL: only ${#names[@]} marked functions found in $model (the pattern no longer matches the sources?)"
  exit 1
fi
symbols=$("$nm" "$lib")
missing=()
for n in "${names[@]}"; do
  # Itanium mangling spells the name as <length><name>; its clones add .default (GCC) or .default.<n> (Clang).
  grep -qE "${#n}${n}[A-Za-z0-9_]*\.default(\.[0-9]+)?\$" <<<"$symbols" || missing+=("$n")
done
if (( ${#missing[@]} > 0 )); then
  echo "FAIL: no baseline clone in $lib for: ${missing[*]}"
  echo "(a declaration in a header without the macro? model/core/target_clones.hpp)"
  exit 1
fi
echo "ok: ${#names[@]} marked functions, each with its baseline clone: ${names[*]}"

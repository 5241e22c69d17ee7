#!/usr/bin/env bash
# Regenerates the seed ensembles of every case that declares ensemble_members (docs/reproducibility.md):
# one `wetdem reference update --case NAME --ensemble` per case, niced, one OpenMP thread, member runs kept in
# OUT (default out/ensemble) so that a killed generation resumes. REUSE_STORED=1: seeds already in the stored
# members files are taken from there (--reuse-stored: the first is rerun as a check), to add members after
# ensemble_members was raised. Usage: ci/ensembles.sh [WETDEM] [CASE...]
set -euo pipefail
cd "$(dirname "$0")/.."
wetdem=${1:-build/release/cli/wetdem}
shift || true
cases=("$@")
if [[ ${#cases[@]} -eq 0 ]]; then
  mapfile -t cases < <(grep -l '^ensemble_members' cases/*/case.toml | xargs -n1 dirname | xargs -n1 basename)
fi
export OMP_NUM_THREADS=1
for c in "${cases[@]}"; do
  start=$(date +%s)
  reuse=()
  [[ ${REUSE_STORED:-0} == 1 ]] && reuse=(--reuse-stored)
  nice -n 10 "$wetdem" reference update --case "$c" --ensemble "${reuse[@]}" --out "${OUT:-out/ensemble}"
  echo "ensemble $c: $(( $(date +%s) - start )) s wall"
done

#!/usr/bin/env bash
# Regenerates the seed ensembles of every case that declares ensemble_members (docs/reproducibility.md):
# one `wetdem reference update --case NAME --ensemble` per case, niced, one OpenMP thread, member runs kept in
# OUT (default out/ensemble) so that a killed generation resumes. Usage: ci/ensembles.sh [WETDEM] [CASE...]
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
  nice -n 10 "$wetdem" reference update --case "$c" --ensemble --out "${OUT:-out/ensemble}"
  echo "ensemble $c: $(( $(date +%s) - start )) s wall"
done

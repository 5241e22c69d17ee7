#!/usr/bin/env bash
# Mutation check of the fast gate (issue #14, docs/reproducibility.md): builds wetdem with one deliberate
# model fault at a time (ci/mutations/*.patch, applied to a copy of the tree, never to the shipped code) and
# runs the fast tier against the bands with the bitwise goldens skipped (`--bitwise skip`: what a user on
# another toolchain runs). Every fault must fail at least one case; the table says which cases catch it, and
# whether a seed band (reference/ensemble/) is among the failing comparisons.
#   ci/mutations.sh [PATCH...]     (default: every ci/mutations/*.patch)
# Environment: CASES="a b" to run only these cases (default: the fast tier); WORK (default build/mutants).
# The copy lives in WORK/src and builds in WORK/src/build/release, the same relative layout as the tree's own
# build, so that ccache (CCACHE_BASEDIR=/work) serves every object but the mutated one. Niced, 1 thread.
# Exit 0 when every fault is caught, 1 when one passes, 2 when a patch does not apply or a build fails.
set -euo pipefail
cd "$(dirname "$0")/.."
tree=$(pwd)
work=$(realpath -m "${WORK:-build/mutants}")
src=$work/src
patches=("$@")
[[ ${#patches[@]} -gt 0 ]] || patches=(ci/mutations/*.patch)
export OMP_NUM_THREADS=1 CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER:-ccache}
export CMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER:-ccache}

# The files a patch mutates, from its +++ lines.
patched_files() { sed -n 's|^+++ b/\([^[:space:]]*\).*|\1|p' "$1"; }
# Pristine again: the mutated files copied back from the tree with a new mtime, so that ninja rebuilds them.
restore() { for f in $(patched_files "$1"); do cp "$tree/$f" "$src/$f"; done; }

# A pristine copy of the tree's tracked and new files (the working state, not only the last commit).
mkdir -p "$src"
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$src"
for p in ci/mutations/*.patch; do restore "$p"; done # an interrupted earlier run may have left a fault
[[ -f $src/build/release/CMakeCache.txt ]] || (cd "$src" && cmake --preset release >/dev/null)

select_args=(--tier fast)
if [[ -n ${CASES:-} ]]; then
  select_args=()
  for c in $CASES; do select_args+=(--case "$c"); done
fi

table=$work/mutations.md
{
  echo "| fault | patch | cases failing (fast tier, bitwise skipped) | seed bands failing | wall |"
  echo "|---|---|---|---|---|"
} >"$table"
status=0
for p in "${patches[@]}"; do
  name=$(basename "$p" .patch)
  if ! (cd "$src" && patch -p1 --quiet --forward <"$tree/$p"); then
    echo "mutations: $p does not apply to this tree (the code it mutates moved): update the patch" >&2
    exit 2
  fi
  start=$(date +%s)
  if ! nice -n 10 cmake --build "$src/build/release" --target wetdem >"$work/$name.build.log" 2>&1; then
    echo "mutations: $name: build failed, see $work/$name.build.log" >&2
    exit 2
  fi
  out=$work/out/$name
  rm -rf "$out"
  set +e
  nice -n 10 "$src/build/release/cli/wetdem" verify --root "$src" --out "$out" --bitwise skip "${select_args[@]}" \
    >"$work/$name.verify.log" 2>&1
  rc=$?
  set -e
  wall=$(( $(date +%s) - start ))
  restore "$p"
  python3 - "$out/summary.json" "$name" "$p" "$rc" "$wall" >>"$table" <<'PY'
import json, sys
path, name, patch, rc, wall = sys.argv[1:]
try:
    s = json.load(open(path))
except Exception as e:
    print(f"| {name} | {patch} | no summary (verify exit {rc}: {e}) | | {wall} s |"); sys.exit(0)
failing, bands = [], []
for c in s["cases"]:
    if c["status"] != "FAIL": continue
    rows = [r for r in s["rows"] if r["case"] == c["case"] and r["status"] == "fail"]
    failing.append(f'{c["case"]} ({len(rows)})' + (" run failed" if not c["run_ok"] else ""))
    nb = [r for r in rows if r["source"].startswith("reference/ensemble/")]
    if nb:
        worst = max(nb, key=lambda r: abs(r["deviation"] or 0) / (r["tolerance"] or 1e-300))
        bands.append(f'{c["case"]}: {len(nb)} (e.g. {worst["quantity"]}: {worst["note"]})')
print(f"| {name} | {patch} | {', '.join(failing) or 'NONE: not caught'} | {'; '.join(bands) or '-'} | {wall} s |")
PY
  if [[ $rc -eq 0 ]]; then
    echo "mutations: $name passed the fast gate: a band too wide or a case too small" >&2
    status=1
  fi
  echo "mutations: $name: verify exit $rc (${wall} s)"
done
echo "mutations: table in $table"
cat "$table"
exit $status

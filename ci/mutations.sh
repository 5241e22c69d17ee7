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
# COMPARE_ONLY=1: no build, no run: compare the outputs an earlier run left in WORK/out/<fault>/ again (with the
# tree's build/release/cli/wetdem), e.g. after the bands were regenerated.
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

# A pristine copy of the tree's tracked and new files (the working state, not only the last commit). A file is
# copied only when its content differs, and then with a new mtime: ninja must never see an older source than
# the object built from another text.
mkdir -p "$src"
stage=$work/stage
rm -rf "$stage"
mkdir -p "$stage"
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$stage"
(cd "$stage" && find . -type f) | while read -r f; do
  if ! cmp -s "$stage/$f" "$src/$f"; then
    mkdir -p "$(dirname "$src/$f")"
    cp "$stage/$f" "$src/$f"
  fi
done
rm -rf "$stage"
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
# compare_and_report OUT NAME PATCH WALL: the compare and report steps on OUT (the tree's references), one table row.
compare_and_report() {
  set +e
  "$tree/build/release/cli/wetdem" verify --root "$tree" --out "$1" --bitwise skip --step compare \
    "${select_args[@]}" >"$work/$2.compare.log" 2>&1
  "$tree/build/release/cli/wetdem" verify --root "$tree" --out "$1" --step report "${select_args[@]}" \
    >>"$work/$2.compare.log" 2>&1
  local rc=$?
  set -e
  python3 "$tree/ci/mutation_row.py" "$1/summary.json" "$2" "$3" "$rc" "$4" >>"$table"
  if [[ $rc -eq 0 ]]; then
    echo "mutations: $2 passed the fast gate: a band too wide or a case too small" >&2
    status=1
  fi
  echo "mutations: $2: verify exit $rc"
}

for p in "${patches[@]}"; do
  name=$(basename "$p" .patch)
  out=$work/out/$name
  if [[ -n ${COMPARE_ONLY:-} ]]; then
    compare_and_report "$out" "$name" "$p" "compare only"
    continue
  fi
  if ! (cd "$src" && patch -p1 --quiet --forward <"$tree/$p"); then
    echo "mutations: $p does not apply to this tree (the code it mutates moved): update the patch" >&2
    exit 2
  fi
  start=$(date +%s)
  if ! nice -n 10 cmake --build "$src/build/release" --target wetdem >"$work/$name.build.log" 2>&1; then
    restore "$p"
    echo "mutations: $name: build failed, see $work/$name.build.log" >&2
    exit 2
  fi
  rm -rf "$out"
  # The run step with the mutant (a failing command is a caught fault too: its case fails)...
  nice -n 10 "$src/build/release/cli/wetdem" verify --root "$src" --out "$out" --step run "${select_args[@]}" \
    >"$work/$name.run.log" 2>&1 || true
  restore "$p"
  # ... then compare and report against the tree's bands.
  compare_and_report "$out" "$name" "$p" "$(( $(date +%s) - start )) s"
done
echo "mutations: table in $table"
cat "$table"
exit $status

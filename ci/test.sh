#!/usr/bin/env bash
# The test suite (README, command 2): install and build if needed, then ctest at the default tier (every
# label but 'heavy') with both compilers: GCC 12 (build/release, the default) and Clang 14 (build/clang).
# The GCC tree's cross-compiler test compares the two builds' outputs bit for bit. Extra arguments go to both
# ctest runs, e.g. `ci/test.sh -L verification`. WETDEM_COMPILERS=gcc skips the Clang build and tests.
set -euo pipefail
cd "$(dirname "$0")/.."
ci/install-deps.sh
ci/build.sh
compilers=${WETDEM_COMPILERS:-gcc clang}
if [[ " $compilers " == *" clang "* ]]; then
  [[ -f build/clang/CMakeCache.txt ]] || cmake --preset clang
  cmake --build --preset clang -j "$(nproc)"
fi
echo "test: GCC build (build/release)"
ctest --preset default "$@"
if [[ " $compilers " == *" clang "* ]]; then
  echo "test: Clang build (build/clang)"
  ctest --preset clang-default "$@"
fi

#!/usr/bin/env bash
# Cross-compiler determinism (issue #21): runs the scenes of this folder with two wetdem binaries built by
# different compilers (GCC and Clang), each on 1 and 2 threads, and requires every output to be equal:
# the CSV curves byte for byte, the HDF5 files (snapshot and curve) value for value with h5diff (exact: no
# tolerance; HDF5 object headers carry creation times, so the files themselves are not byte-equal).
# Scenes: a random-packing preparation (200 spheres, radius expansion), a fixed-skeleton SWCC and a relaxed
# suction test, both starting from that preparation.
# usage: compare.sh WETDEM PEER_WETDEM WORKDIR    (exit 77 = skipped: no peer binary)
set -euo pipefail
exe=$(realpath "$1") peer=$(realpath -m "$2") work=$3
here=$(cd "$(dirname "$0")" && pwd)
if [[ ! -x "$peer" ]]; then
  echo "SKIP: no second-compiler build at $peer (ci/test.sh builds one with Clang)"
  exit 77
fi
if ! command -v h5diff >/dev/null; then
  echo "SKIP: h5diff not found (Debian package hdf5-tools)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
runs=()
for bin in "$exe" "$peer"; do
  for threads in 1 2; do
    tag=$(basename "$(dirname "$(dirname "$bin")")")-t$threads
    dir=$work/$tag
    mkdir -p "$dir" && cp "$here"/*.toml "$dir"/
    for scene in prepare fixed-swcc relaxed; do
      (cd "$dir" && OMP_NUM_THREADS=$threads OMP_WAIT_POLICY=PASSIVE "$bin" run "$scene.toml" --out . --quiet \
        >/dev/null) || { echo "FAIL: $bin run $scene.toml (threads $threads)"; exit 1; }
    done
    runs+=("$dir")
  done
done
ref=${runs[0]}
status=0
for dir in "${runs[@]:1}"; do
  for f in fixed-swcc.csv relaxed.csv; do
    if cmp -s "$ref/$f" "$dir/$f"; then echo "equal: $f ($(basename "$ref") = $(basename "$dir"))"
    else echo "DIFFER: $f ($(basename "$ref") vs $(basename "$dir"))"; diff "$ref/$f" "$dir/$f" | head -6; status=1; fi
  done
  for f in prepare.h5 fixed-swcc.h5 relaxed.h5; do
    if h5diff -q "$ref/$f" "$dir/$f" >/dev/null; then echo "equal: $f ($(basename "$ref") = $(basename "$dir"))"
    else echo "DIFFER: $f ($(basename "$ref") vs $(basename "$dir"))"; h5diff -r "$ref/$f" "$dir/$f" | head -8; status=1; fi
  done
done
exit $status

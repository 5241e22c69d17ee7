#!/usr/bin/env bash
# Installs wetdem's build and run dependencies from Debian 12 packages. Idempotent: when every package is
# already installed it does nothing (no apt-get update), so a configured machine skips it in well under a second.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config git          # toolchain
  libeigen3-dev libgsl-dev libhdf5-dev          # numerics and snapshots
  nlohmann-json3-dev libcli11-dev libtomlplusplus-dev  # JSON output, the CLI, scene files
  catch2 libbenchmark-dev                       # tests (Catch2 2.13 with Catch.cmake) and bench/
  libboost-dev                                  # quad-precision references in tests (Boost.Multiprecision)
  gnuplot-nox                                   # report figures
  hdf5-tools                                    # h5diff: the cross-compiler test compares HDF5 outputs
  pybind11-dev python3-dev python3-numpy python3-matplotlib  # the Python module (python/), its example plot
  clang libclang-rt-14-dev libomp-dev            # the scene fuzzer (libFuzzer, sanitizers)
  yade                                          # Yade 2023.02a: cross-checks against the paper's platform (tests/yade)
)
# Opt-in, WETDEM_SLURM=1: the one-node Slurm of `ctest -L slurm` (docs/cluster.md; skipped without them). Not by
# default: their maintainer scripts register system daemons in every container, for one test.
if [[ "${WETDEM_SLURM:-0}" == 1 ]]; then
  packages+=(slurm-wlm munge)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: error: packages missing and not root; run as root: apt-get install ${missing[*]}" >&2
  exit 2
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"

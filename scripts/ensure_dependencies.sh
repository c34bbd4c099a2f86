#!/usr/bin/env bash
# Installs, with apt-get, the Debian 12 packages thicket needs that this machine lacks.
# Sourced or run by scripts/quickstart.sh and scripts/test.sh; safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libboost-dev libboost-program-options-dev libboost-graph-dev libboost-filesystem-dev
  libeigen3-dev libhdf5-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libomp-dev
  # Highway: the pair kernels' SIMD lanes with run-time dispatch (physics/src/pair_kernels.cpp).
  libhwy-dev
  python3-numpy python3-h5py python3-matplotlib python3-scipy python3-yaml python3-networkx
  openmpi-bin
  # The fuzz preset (fuzz/, docs/fuzzing.md): clang with libFuzzer and the sanitizer runtimes
  # (libclang_rt.fuzzer, .asan, .ubsan); llvm-14 for llvm-symbolizer, which puts file:line
  # into the sanitizers' reports (of the gcc asan preset too). clang links against gcc's
  # libstdc++, which clang-14 depends on, and the same -dev packages as above.
  clang-14 libclang-rt-14-dev llvm-14
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} > 0)); then
  echo "thicket: installing missing Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

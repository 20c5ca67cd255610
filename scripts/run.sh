#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine:
#   scripts/run.sh main   install what is missing, build, run the bundled sweep and the config A optimization
#   scripts/run.sh test   install what is missing, build, run every test
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake git libeigen3-dev libtbb-dev libhdf5-dev hdf5-tools libcli11-dev
          zlib1g-dev catch2 libtomlplusplus-dev libnlopt-cxx-dev libpagmo-dev librandom123-dev libopenmpi-dev openmpi-bin python3-h5py python3-numpy python3-matplotlib python3-pandas)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}" >&2
  local sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >&2
}

# One build for both commands (the same configuration, every target: theo, its modules, the tests
# and benchmarks), so `test` after `main` builds nothing again. Warnings are errors: this script
# installs the Debian 12 toolchain the code is kept warning-free on.
build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTHEO_WARNINGS_AS_ERRORS=ON >/dev/null
  cmake --build build -j"$(nproc)"
}

case "${1:-}" in
  main)
    install_missing; build >&2
    ./build/theo sweep studies/sweeps/bundled_payload_pitch.toml -o build/bundled.h5 --overwrite
    echo "successful cases: ./build/theo export build/bundled.h5 --csv build/successful.csv --successful" \
         "(or open build/bundled.h5 in h5py: see README.md)"
    # The design answer: configuration A's coarse seed sweep, then its best cases optimized to the
    # lightest vehicle on the 400 km orbit within the limits.
    ./build/theo optimize studies/optimize/config_a_optimize.toml -o build/optimum.h5 --overwrite
    ;;
  test)
    install_missing; build
    ctest --test-dir build --output-on-failure -j"$(nproc)"
    ;;
  *) echo "usage: scripts/run.sh main|test" >&2; exit 2 ;;
esac

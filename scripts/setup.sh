#!/bin/bash
# Installs the Debian packages yieldscale needs (only those missing) and builds it, Release, into
# build/. Safe to rerun. Needs root or sudo for apt-get the first time.
set -euo pipefail
cd "$(dirname "$0")/.."
PKGS=(cmake ninja-build g++ git libgtest-dev libbenchmark-dev libfmt-dev nlohmann-json3-dev libtomlplusplus-dev
      libgsl-dev libsqlite3-dev sqlite3 zlib1g-dev libopenmpi-dev openmpi-bin python3-matplotlib
      python3-numpy python3-ase python3-pandas python3-dev pybind11-dev lammps)
missing=()
for p in "${PKGS[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ ! -f build/CMakeCache.txt ]; then
  cmake --preset release -G Ninja
fi
cmake --build --preset release
echo "setup: built build/yieldscale"

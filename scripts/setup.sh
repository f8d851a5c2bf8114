#!/usr/bin/env bash
# Installs what liq needs on Debian 12 (as root; apt-get only for what is missing) and builds
# it in build/. Safe to run again: it only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(build-essential cmake libeigen3-dev libopenmpi-dev openmpi-bin libhdf5-dev hdf5-tools
          libgsl-dev libyaml-cpp-dev libgtest-dev libcli11-dev
          python3-numpy python3-h5py python3-matplotlib python3-scipy python3-yaml
          chromium chromium-driver python3-selenium)  # the last three: the report's browser test
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [ "$(id -u)" != 0 ]; then
    echo "setup: these Debian packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"

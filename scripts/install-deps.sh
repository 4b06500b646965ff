#!/usr/bin/env bash
# Installs the Debian packages nlcwfs builds and tests with. Idempotent: it
# asks apt only for what is missing, so a second run is quick.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libkissfft-dev libfftw3-dev
  libgtest-dev googletest libbenchmark-dev
  libcfitsio-dev libpng-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libsqlite3-dev
  verilator yosys zlib1g-dev
  python3-numpy python3-matplotlib python3-scipy python3-astropy
  pybind11-dev python3-dev python3-pytest
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

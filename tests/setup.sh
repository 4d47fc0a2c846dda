#!/usr/bin/env bash
# Set-up shared by every entry point: install missing Debian packages (quiet and idempotent),
# then configure and build rsph in build/ (Release). Run as root on Debian.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(build-essential cmake libtbb-dev libeigen3-dev libnanoflann-dev libhdf5-dev doctest-dev
          libyaml-cpp-dev libcli11-dev libbenchmark-dev nlohmann-json3-dev
          python3-h5py python3-matplotlib python3-numpy python3-pil)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" >/dev/null

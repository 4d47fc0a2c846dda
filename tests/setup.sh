#!/usr/bin/env bash
# Set-up shared by every entry point: install missing Debian packages (quiet and idempotent),
# then configure and build rsph in build/ (Release). Run as root on Debian.
# RSPH_CLIENTS=1 also installs the clients that tests/clients/ check (yt, ParaView with
# pvpython; about 0.5 GB); without them the client_* tests are skipped.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
packages=(build-essential cmake libtbb-dev libeigen3-dev libnanoflann-dev libhdf5-openmpi-dev doctest-dev
          libyaml-cpp-dev libcli11-dev libbenchmark-dev nlohmann-json3-dev libopenmpi-dev openmpi-bin
          python3-h5py python3-matplotlib python3-numpy python3-pil)
if [[ "${RSPH_CLIENTS:-0}" == 1 ]]; then
  # python3-paraview holds pvpython: without recommends, paraview alone does not pull it in.
  packages+=(python3-yt paraview python3-paraview)
fi
if [[ "${RSPH_FUZZ:-0}" == 1 ]]; then
  # libFuzzer (tests/fuzz/run.sh --libfuzzer): clang and its runtime libraries.
  packages+=(clang libclang-rt-14-dev)
fi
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
# import rsph_yt / rsph_paraview in /usr/bin/python3 and pvpython (which shares its site
# folders) without PYTHONPATH: a .pth naming this checkout's python/ folder.
site="$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])' 2>/dev/null || true)"
if [[ -n "$site" ]] && mkdir -p "$site" 2>/dev/null && [[ -w "$site" ]]; then
  echo "$root/python" > "$site/rsph.pth"
else
  echo "setup: cannot write rsph.pth into ${site:-the site folder}; use PYTHONPATH=$root/python"
fi
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" >/dev/null

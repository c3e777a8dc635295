#!/usr/bin/env bash
# Installs the Debian 12 packages the engine needs, only those that are missing.
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libxsimd-dev libtbb-dev libbenchmark-dev libgtest-dev libtomlplusplus-dev qemu-user python3 python3-matplotlib python3-numpy paraview python3-paraview clang-14 libclang-rt-14-dev libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

#!/usr/bin/env bash
# Installs what keepaway3d needs to build, test and draw its figures, from
# Debian's packages (chromium: the replay page's test in a browser). Safe to run
# again: only missing packages are installed.
set -euo pipefail
pkgs=(cmake ninja-build g++ pkg-config zlib1g-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
      libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox clang libclang-rt-14-dev
      python3 python3-dev python3-numpy python3-pytest python3-venv python3-setuptools python3-wheel pybind11-dev iproute2 procps libopenmpi-dev openmpi-bin chromium)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

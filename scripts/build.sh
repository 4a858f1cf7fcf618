#!/usr/bin/env bash
# usage: scripts/build.sh [release|asan]   builds into build/ or build-asan/
# A fresh tree is a unity build (CMake's; each target's files compiled in
# batches of 16): it builds in about half the time, and CI keeps every file's
# own names from clashing with its batch's. An edit then recompiles its whole
# batch: KA_UNITY=0 turns it off for everyday work (KA_UNITY=1 back on); an
# existing tree keeps what it has.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="${1:-release}"
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
case "$kind" in
  release) dir="$root/build"; flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan) dir="$root/build-asan"; flags=(-DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1" -DKA_SANITIZE=ON -DKA_BUILD_BENCHMARKS=OFF -DKA_PYTHON=OFF) ;;
  *) echo "usage: scripts/build.sh [release|asan]" >&2; exit 2 ;;
esac
unity="${KA_UNITY:-}"
[ -z "$unity" ] && [ ! -f "$dir/CMakeCache.txt" ] && unity=1
case "$unity" in
  1) flags+=(-DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16) ;;
  0) flags+=(-DCMAKE_UNITY_BUILD=OFF) ;;
esac
cmake -S "$root" -B "$dir" -G Ninja "${flags[@]}" "${launcher[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)"

#!/usr/bin/env bash
# Builds the libFuzzer target(s) with clang: the SimSpark parser, decoder,
# monitor scene graph and framer, with AddressSanitizer and UBSan.
# usage: fuzz/build.sh [BUILD_DIR]   (default: fuzz/build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
out="${1:-$here/build}"
mkdir -p "$out"
cxx="$(command -v clang++-14 || command -v clang++)"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -ffp-contract=off
       -I "$root/src")
# the sources the target needs: the simspark input side and what it uses
srcs=("$root/src/simspark/sexp.cc" "$root/src/simspark/framing.cc" "$root/src/simspark/perceptors.cc"
      "$root/src/simspark/monitor.cc" "$root/src/simspark/effectors.cc" "$root/src/sim/io/percept.cc")
"$cxx" "${flags[@]}" "$here/simspark_fuzz.cc" "${srcs[@]}" -o "$out/simspark_fuzz"
echo "$out/simspark_fuzz"

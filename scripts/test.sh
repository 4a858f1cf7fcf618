#!/usr/bin/env bash
# Sets everything up, builds in Release and under AddressSanitizer +
# UndefinedBehaviorSanitizer, and runs every test in both (and the Python
# package's tests against the Release build); then fuzzes the SimSpark
# parser for a bounded time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
# the live tests start their own rcssserver3d (when one is installed) and
# must stop it: any server left behind by the tests is a failure
servers_before=$(pgrep -x rcssserver3d | sort || true)
bash scripts/build.sh release
ctest --test-dir build --output-on-failure -j "$(nproc)"
bash scripts/test_python.sh
bash scripts/build.sh asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
if [ -x fuzz/run.sh ] || [ -f fuzz/run.sh ]; then
  bash fuzz/run.sh "${KA_FUZZ_SECONDS:-30}"
fi
servers_after=$(pgrep -x rcssserver3d | sort || true)
left=$(comm -13 <(echo "$servers_before") <(echo "$servers_after") | grep . || true)
if [ -n "$left" ]; then
  echo "test.sh: the tests left rcssserver3d running: $(echo $left)" >&2
  exit 1
fi

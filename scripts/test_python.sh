#!/usr/bin/env bash
# usage: scripts/test_python.sh [build-dir]   the Python package's tests
# (python/tests) against the extension built in build-dir/python (default
# build/), found through PYTHONPATH: no install needed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
if ! ls "$build"/python/_keepaway3d*.so >/dev/null 2>&1; then
  echo "test_python.sh: no _keepaway3d extension in $build/python (pybind11-dev and python3-dev: scripts/setup.sh)" >&2
  exit 1
fi
# an interpreter with numpy and pytest: the one the extension was built for first, then
# python3, then Debian's (which has them after scripts/setup.sh)
built=$(sed -n 's/^_\{0,1\}Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt" 2>/dev/null | head -1)
py=""
for c in $built python3 /usr/bin/python3; do
  if "$c" -c 'import numpy, pytest' >/dev/null 2>&1; then py="$c"; break; fi
done
if [ -z "$py" ]; then
  echo "test_python.sh: no python3 with numpy and pytest (python3-numpy, python3-pytest: scripts/setup.sh)" >&2
  exit 1
fi
cd "$root"
KA_PYTHON_BUILD="$build/python" PYTHONPATH="$build/python:$root/python${PYTHONPATH:+:$PYTHONPATH}" \
  "$py" -m pytest -q -p no:cacheprovider python/tests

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
# an interpreter with numpy and pytest (Debian's python3 has them after scripts/setup.sh)
py=""
for c in python3 /usr/bin/python3; do
  if "$c" -c 'import numpy, pytest' >/dev/null 2>&1; then py="$c"; break; fi
done
if [ -z "$py" ]; then
  echo "test_python.sh: no python3 with numpy and pytest (python3-numpy, python3-pytest: scripts/setup.sh)" >&2
  exit 1
fi
cd "$root"
KA_PYTHON_BUILD="$build/python" PYTHONPATH="$build/python:$root/python${PYTHONPATH:+:$PYTHONPATH}" \
  "$py" -m pytest -q -p no:cacheprovider python/tests

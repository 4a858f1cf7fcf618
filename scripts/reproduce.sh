#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job into out/ (pass
# --quick for the small version). Extra arguments go to the command.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh release
./build/src/apps/keepaway3d reproduce --out out "$@"

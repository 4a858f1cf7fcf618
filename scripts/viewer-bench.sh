#!/usr/bin/env bash
# Measures a replay page in headless Chromium (docs/viewer.md): how long it
# takes to open (script start and first frame drawn, from the navigation's
# start), how long one frame takes to draw, and how smoothly it plays at real
# speed for 3 s (frames per second, frames later than 1.5 median intervals).
# The page is served on a local port for the measurement only: the result
# comes back in a request's path.
# usage: scripts/viewer-bench.sh PAGE.html [REPEATS]
set -euo pipefail
page="$1"
repeats="${2:-3}"
chromium="${KA_CHROMIUM:-$(command -v chromium || command -v chromium-browser || true)}"
[ -n "$chromium" ] || { echo "viewer-bench: chromium is not installed" >&2; exit 2; }
tmp="$(mktemp -d)"
cp "$page" "$tmp/page.html"
port=$((20000 + RANDOM % 20000))
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$tmp" >"$tmp/http.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; rm -rf "$tmp"' EXIT
sleep 1
for i in $(seq "$repeats"); do
  timeout 30 "$chromium" --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1 \
    --window-size=1280,760 --user-data-dir="$tmp/profile$i" "http://127.0.0.1:$port/page.html#bench" \
    >/dev/null 2>&1 || true
done
grep -o 'KA_BENCH?[^ ]*' "$tmp/http.log" |
  python3 -c 'import sys, urllib.parse; [print(urllib.parse.unquote(l.strip()[9:])) for l in sys.stdin]'

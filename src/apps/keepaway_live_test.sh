#!/usr/bin/env bash
# simspark keepaway killed with SIGKILL after its first episode, then run again on the same
# --out: it plays only the episodes left, and its summary says one was resumed. Needs the real
# server (scripts/rcssserver3d.sh); without one it says so and skips (exit 77).
# usage: keepaway_live_test.sh KEEPAWAY3D_BINARY SOURCE_DIR
set -u
bin="$1"
src="$2"
tmp="$(mktemp -d)"
pid=""
cleanup() { [ -n "$pid" ] && bash "$src/scripts/rcssserver3d.sh" stop "$pid" >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
start() {
  local line rc
  line=$(bash "$src/scripts/rcssserver3d.sh" start --sync --home "$tmp/home$1" 2>"$tmp/start.err"); rc=$?
  if [ "$rc" -eq 2 ]; then echo "SKIP: no rcssserver3d installed: $(cat "$tmp/start.err")"; exit 77; fi
  [ "$rc" -eq 0 ] || { echo "FAIL: the server did not start: $(cat "$tmp/start.err")"; exit 1; }
  read -r pid ap mp <<<"$line"
}
run() { "$bin" simspark keepaway --sync --port "$ap" --monitor-port "$mp" --timeout 20 --episodes 1 \
          --behaviors random --trackers naive,ekf --no-embedded --set keepaway.max_episode_s=6 --out "$tmp/out"; }
start 1
run >/dev/null 2>"$tmp/err1" &
kp=$!
for _ in $(seq 1 1200); do
  [ -f "$tmp/out/progress.jsonl" ] && [ "$(wc -l <"$tmp/out/progress.jsonl")" -ge 2 ] && break
  sleep 0.05
done
kill -9 "$kp" 2>/dev/null
wait "$kp" 2>/dev/null
bash "$src/scripts/rcssserver3d.sh" stop "$pid" >/dev/null; pid=""
[ "$(wc -l <"$tmp/out/progress.jsonl")" -eq 2 ] || { echo "FAIL: not one finished episode at the kill: $(cat "$tmp/err1")"; exit 1; }
[ ! -e "$tmp/out/summary.json" ] || { echo "FAIL: a summary from a killed run"; exit 1; }
start 2
run >/dev/null 2>"$tmp/err2" || { echo "FAIL: the resumed run: $(tail -1 "$tmp/err2")"; exit 1; }
grep -q "episode 2/2" "$tmp/err2" || { echo "FAIL: the resumed run did not play only the episode left: $(cat "$tmp/err2")"; exit 1; }
grep -q '"resumed_episodes": 1' "$tmp/out/summary.json" || { echo "FAIL: the summary does not say one episode was resumed"; exit 1; }
[ "$(wc -l <"$tmp/out/progress.jsonl")" -eq 3 ] || { echo "FAIL: progress.jsonl does not hold both episodes"; exit 1; }
echo "keepaway live: kill and resume passed"

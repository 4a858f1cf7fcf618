#!/usr/bin/env bash
# The monitor log and the replay page end to end: --monitor-log on track,
# baselines and learn --eval; the same seed gives the same bytes and the same
# results as without the log; `view` writes a page, and bad input to it (not
# a monitor log, a truncated log, another episode's beliefs) gets one line on
# stderr, exit status 2 and no page.
# usage: view_cli_test.sh KEEPAWAY3D_BINARY TESTDATA_DIR
set -u
bin="$1"
data="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
expect_bad() {
  local name="$1" page="$2"; shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$? lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && [ ! -e "$page" ]; then ok; else
    bad "$name: exit $rc, $lines stderr lines, page $( [ -e "$page" ] && echo written || echo absent): $(head -c 300 "$tmp/err")"
  fi
}
run() { "$bin" "$@" >"$tmp/out" 2>"$tmp/err" || bad "$*: exit $?: $(head -c 300 "$tmp/err")"; }

# baselines: two episodes logged, twice; and once without the log
run baselines --episodes 3 --behaviors hand-coded --trackers ekf --seed 4 --out "$tmp/b1" \
  --monitor-log "$tmp/b1/game.log.gz" --episodes-to-log 0,2
run baselines --episodes 3 --behaviors hand-coded --trackers ekf --seed 4 --out "$tmp/b2" \
  --monitor-log "$tmp/b2/game.log.gz" --episodes-to-log 0,2
run baselines --episodes 3 --behaviors hand-coded --trackers ekf --seed 4 --out "$tmp/b0"
cmp -s "$tmp/b1/game.log.gz" "$tmp/b2/game.log.gz" && ok || bad "same seed, different monitor logs"
cmp -s "$tmp/b1/game.beliefs.csv" "$tmp/b2/game.beliefs.csv" && ok || bad "same seed, different beliefs"
cmp -s "$tmp/b1/episodes_hand-coded_ekf.csv" "$tmp/b0/episodes_hand-coded_ekf.csv" && ok || bad "the log changed the episodes"
[ "$(grep -c '^# episode ' "$tmp/b1/game.beliefs.csv")" -eq 2 ] && ok || bad "two episodes expected in the beliefs"
zcat "$tmp/b1/game.log.gz" | head -1 | grep -q '(RSG 0 1)' && ok || bad "the log does not start with a full frame"
# view: the beliefs beside the log are found, the page written
run view "$tmp/b1/game.log.gz" --out "$tmp/b1/page.html"
grep -q '"trackers":\["ekf"\]' "$tmp/b1/page.html" && ok || bad "the page lacks the beliefs"
# a real server's log replays too
run view "$data/simspark/pair_monitor.txt" --out "$tmp/real.html"
[ -s "$tmp/real.html" ] && ok || bad "no page for the real server's log"

# track and learn --eval write logs as well
run track --runs 1 --seeds 1 --scenario standing --set standing.duration_s=4 --out "$tmp/t" --monitor-log "$tmp/t/run.log"
[ -s "$tmp/t/run.log" ] && [ -s "$tmp/t/run.beliefs.csv" ] && ok || bad "track wrote no monitor log"
grep -q ',est_naive_x,est_naive_y,.*,est_ekf_x,est_ekf_y' "$tmp/t/run.beliefs.csv" && ok || bad "track's beliefs lack the trackers"
run learn --hours 0.01 --seeds 1 --tracker ekf --baseline-episodes 0 --set learn.eval_episodes=0 --out "$tmp/l"
pol=$(ls "$tmp/l/policies/"* 2>/dev/null | head -1)
if [ -n "$pol" ]; then
  run learn --eval "$pol" --episodes 2 --tracker ekf --out "$tmp/le" --monitor-log "$tmp/le/eval.log.gz" --episodes-to-log 1
  [ "$(grep -c '^# episode .*learned ekf episode 1' "$tmp/le/eval.beliefs.csv")" -eq 1 ] && ok || bad "learn --eval's log"
else
  bad "learn wrote no policy"
fi

# bad input: one line, exit 2, nothing written
expect_bad "selection without a log" "$tmp/x1" baselines --episodes 1 --episodes-to-log 0 --out "$tmp/x1"
expect_bad "bad selection" "$tmp/x2/g.log" baselines --episodes 1 --monitor-log "$tmp/x2/g.log" --episodes-to-log 1-x --out "$tmp/x2"
expect_bad "episode not run" "$tmp/x3/g.log" baselines --episodes 2 --monitor-log "$tmp/x3/g.log" --episodes-to-log 5 --out "$tmp/x3"
expect_bad "view: not a monitor log" "$tmp/p1.html" view "$data/simspark/pair_alpha.txt" --out "$tmp/p1.html"
expect_bad "view: no such file" "$tmp/p2.html" view "$tmp/none.log" --out "$tmp/p2.html"
zcat "$tmp/b1/game.log.gz" | head -c 300000 >"$tmp/cut.log"
expect_bad "view: truncated log" "$tmp/p3.html" view "$tmp/cut.log" --out "$tmp/p3.html"
head -c 200000 "$tmp/b1/game.log.gz" >"$tmp/cut.log.gz"
expect_bad "view: truncated gzip" "$tmp/p4.html" view "$tmp/cut.log.gz" --out "$tmp/p4.html"
run baselines --episodes 2 --behaviors hand-coded --trackers ekf --seed 5 --out "$tmp/b3" --monitor-log "$tmp/b3/other.log"
expect_bad "view: another episode's beliefs" "$tmp/p5.html" view "$tmp/b1/game.log.gz" --beliefs "$tmp/b3/other.beliefs.csv" --out "$tmp/p5.html"
expect_bad "view: beliefs not a beliefs file" "$tmp/p6.html" view "$tmp/b1/game.log.gz" --beliefs "$data/simspark/pair_monitor.txt" --out "$tmp/p6.html"

echo "view: $pass passed, $fail failed"
[ "$fail" -eq 0 ]

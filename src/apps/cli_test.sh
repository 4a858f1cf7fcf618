#!/usr/bin/env bash
# Command-line contract: bad input gets one line on stderr and exit status 2,
# nothing half-written; good input writes the contract's files.
# usage: cli_test.sh KEEPAWAY3D_BINARY
set -u
bin="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
expect_bad() {
  local name="$1"; shift
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/err")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "FAIL $name: exit $rc, $lines stderr lines: $(head -c 300 "$tmp/err")"
  fi
}
expect_bad "unknown command" frobnicate
expect_bad "unknown option" track --frobnicate
expect_bad "bad number" track --runs abc
expect_bad "zero runs" track --runs 0
expect_bad "unknown scenario" track --scenario moon
expect_bad "unknown parameter" track --runs 1 --set vision.nonsense=1
expect_bad "bad parameter value" track --runs 1 --set vision.sigma_horizontal_deg=-1
expect_bad "not a number" track --runs 1 --set ekf.p0=lots
expect_bad "missing log" track --replay "$tmp/none.csv" --out "$tmp/r"
printf 'not,a,log\n1,2,3\n' >"$tmp/bad.csv"
expect_bad "malformed log" track --replay "$tmp/bad.csv" --out "$tmp/r2"
printf '[vision\nsigma=1\n' >"$tmp/bad.toml"
expect_bad "malformed config" track --runs 1 --config "$tmp/bad.toml" --out "$tmp/r3"
expect_bad "unknown keeper tracker" baselines --episodes 1 --trackers naive telepathy --out "$tmp/r4"
expect_bad "zero episodes" baselines --episodes 0 --out "$tmp/r5"
# a parameter only a later stage uses is refused before the first stage writes
expect_bad "bad keepaway parameter in reproduce" reproduce --quick --set keepaway.region_length_m=30 --out "$tmp/r6"
expect_bad "bad keepaway parameter in track" track --runs 1 --set keepaway.region_length_m=30 --out "$tmp/r7"
expect_bad "bad standing window" simspark track --set standing.exclude_after_placement_s=5 --port 1 --out "$tmp/r8"
expect_bad "unknown behaviour" simspark agent --behavior dance --port 1 --out "$tmp/r9"
expect_bad "unknown live scenario" simspark track --scenario moon --port 1 --out "$tmp/r10"
expect_bad "unknown robot type" simspark agent --behavior soccer --type 9 --port 1 --out "$tmp/r11"
expect_bad "unknown robot type in soccer" simspark track --scenario soccer --type 9 --port 1 --out "$tmp/r12"
expect_bad "no server" simspark agent --behavior soccer --port 1 --monitor-port 0 --out "$tmp/r13"
# --draw: a bad viewer address is named and refused before any server is asked (port 1: none)
expect_draw_bad() {
  local name="$1" says="$2"; shift 2
  expect_bad "$name" "$@"
  if ! grep -qF -- "$says" "$tmp/err"; then
    fail=$((fail + 1))
    echo "FAIL $name: stderr does not say '$says': $(head -c 300 "$tmp/err")"
  fi
}
expect_draw_bad "draw: bad port" "--draw: bad port 'x'" simspark agent --draw 127.0.0.1:x --port 1 --out "$tmp/d1"
expect_draw_bad "draw: bad host" "--draw: bad host" simspark track --draw :32769 --port 1 --out "$tmp/d2"
expect_draw_bad "draw: soccer" "--draw: bad port '0'" simspark track --scenario soccer --draw 127.0.0.1:0 --port 1 --out "$tmp/d3"
expect_draw_bad "draw: good, no server" "no server listening" simspark agent --draw 127.0.0.1 --port 1 --monitor-port 0 --out "$tmp/d4"
# sweep plans: bad input is refused before anything is written
sweep_plan() { printf 'command = "track"\nseeds = [1]\n[options]\nruns = 1\n%b\n' "$1" >"$tmp/$2.toml"; }
sweep_plan '[grid]\n"ekf.measurement_noise" = [0.001]' good_sweep
printf 'command = "track"\nfrobnicate = 1\nseeds = [1]\n[grid]\n"ekf.measurement_noise" = [0.001]\n' >"$tmp/sweep_key.toml"
sweep_plan 'frobnicate = 1\n[grid]\n"ekf.measurement_noise" = [0.001]' sweep_option
sweep_plan '[grid]\n"ekf.nonsense" = [0.001]' sweep_param
sweep_plan '[grid]\n"ekf.measurement_noise" = []' sweep_empty
sweep_plan '[grid]' sweep_nogrid
expect_bad "sweep: unknown plan key" sweep "$tmp/sweep_key.toml" --out "$tmp/s1"
expect_bad "sweep: unknown option" sweep "$tmp/sweep_option.toml" --out "$tmp/s12"
expect_bad "sweep: unknown parameter in the grid" sweep "$tmp/sweep_param.toml" --out "$tmp/s2"
expect_bad "sweep: empty grid list" sweep "$tmp/sweep_empty.toml" --out "$tmp/s3"
expect_bad "sweep: empty grid" sweep "$tmp/sweep_nogrid.toml" --out "$tmp/s4"
expect_bad "sweep: missing plan" sweep "$tmp/none.toml" --out "$tmp/s5"
expect_bad "sweep: shard 0/3" sweep "$tmp/good_sweep.toml" --shard 0/3 --out "$tmp/s6"
expect_bad "sweep: shard 4/3" sweep "$tmp/good_sweep.toml" --shard 4/3 --out "$tmp/s7"
expect_bad "sweep: shard x/y" sweep "$tmp/good_sweep.toml" --shard x/y --out "$tmp/s8"
expect_bad "sweep: merge of nothing" sweep "$tmp/good_sweep.toml" --merge --out "$tmp/s9"
expect_bad "sweep: --mpi with --shard" sweep "$tmp/good_sweep.toml" --mpi --shard 1/2 --out "$tmp/s10"
expect_bad "sweep: bad --set" sweep "$tmp/good_sweep.toml" --set ekf.measurement_noise=-1 --out "$tmp/s11"
for d in s1 s2 s3 s4 s5 s6 s7 s8 s9 s10 s11 s12; do
  if [ -e "$tmp/$d" ]; then fail=$((fail + 1)); echo "FAIL: sweep $d written for bad input"; fi
done
for d in r r2 r3 r4 r5; do
  if [ -e "$tmp/$d/summary.json" ]; then fail=$((fail + 1)); echo "FAIL: $d/summary.json written for bad input"; fi
done
expect_bad "calibrate: unknown robot type" simspark calibrate --robot-type 9 --port 1 --out "$tmp/r14"
expect_bad "calibrate: unknown part" simspark calibrate --parts walk,dance --port 1 --out "$tmp/r15"
# no server: one line, and the (empty) measurement kept, marked incomplete
expect_bad "calibrate: no server" simspark calibrate --port 1 --monitor-port 1 --out "$tmp/cal"
if grep -q '"complete": false' "$tmp/cal/summary.json" 2>/dev/null && [ -s "$tmp/cal/calibration.toml" ]; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: calibrate without a server did not keep its outputs"
fi
for d in r6 r7 r8 r9 r10 r11 r12 r13 r14 r15; do
  if [ -e "$tmp/$d" ]; then fail=$((fail + 1)); echo "FAIL: $d written for bad input"; fi
done
# good input: the files of the contract, a log, and its replay
if "$bin" track --runs 1 --seed 3 --out "$tmp/ok" --log "$tmp/ok/log.csv" >/dev/null 2>&1 &&
   [ -s "$tmp/ok/summary.json" ] && [ -s "$tmp/ok/errors.csv" ] && [ -s "$tmp/ok/log.csv" ]; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: track did not write its outputs"
fi
if "$bin" track --replay "$tmp/ok/log.csv" --out "$tmp/rep" >/dev/null 2>&1 && [ -s "$tmp/rep/summary.json" ]; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: replay of a good log"
fi
printf '[vision]\nsigma_horizontal_deg = 0.2\n' >"$tmp/good.toml"
if "$bin" params --config "$tmp/good.toml" | grep -q '^vision.sigma_horizontal_deg *0.2 '; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: params did not apply the TOML file"
fi
# learn killed with SIGKILL and resumed with --resume CK alone ends as a straight run does
learn=(learn --hours 2 --seeds 1 --tracker naive --baseline-episodes 0 --seed 5)
"$bin" "${learn[@]}" --out "$tmp/straight" >/dev/null 2>&1
"$bin" "${learn[@]}" --checkpoint "$tmp/ck" --checkpoint-every 0.02 --out "$tmp/killed" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1500); do [ -s "$tmp/ck" ] && break; sleep 0.02; done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
if "$bin" learn --resume "$tmp/ck" --baseline-episodes 0 --out "$tmp/resumed" >/dev/null 2>&1 &&
   cmp -s "$tmp/straight/episodes_naive_seed0.csv" "$tmp/resumed/episodes_naive_seed0.csv" &&
   cmp -s "$tmp/straight/curve.csv" "$tmp/resumed/curve.csv"; then
  pass=$((pass + 1))
else
  fail=$((fail + 1)); echo "FAIL: a killed learn resumed with --resume alone differs from a straight run"
fi
expect_bad "resume with a disagreeing option" learn --resume "$tmp/ck" --hours 3 --out "$tmp/r9"
expect_bad "resume with a disagreeing override" learn --resume "$tmp/ck" --set sarsa.alpha=0.5 --out "$tmp/r10"
# simspark keepaway: bad input is one line and exit 2, refused before a server is asked (port 1: none)
ka=(simspark keepaway --port 1 --monitor-port 1 --timeout 2)
expect_bad "keepaway: unknown behaviour" "${ka[@]}" --behaviors random,dance --out "$tmp/k1"
expect_bad "keepaway: unknown tracker" "${ka[@]}" --trackers naive,telepathy --out "$tmp/k2"
expect_bad "keepaway: learned without a policy" "${ka[@]}" --behaviors learned --out "$tmp/k3"
expect_bad "keepaway: zero episodes" "${ka[@]}" --episodes 0 --out "$tmp/k4"
expect_bad "keepaway: no server" "${ka[@]}" --episodes 1 --out "$tmp/k5"
expect_bad "keepaway: not a policy file" "${ka[@]}" --policy "$tmp/good.toml" --out "$tmp/k6"
"$bin" learn --hours 0.05 --seeds 1 --tracker naive --baseline-episodes 0 --set keepaway.keepers=4 --out "$tmp/l4" >/dev/null 2>&1
p4=$(ls "$tmp"/l4/policies/* 2>/dev/null | head -1)
if [ -n "$p4" ]; then
  expect_bad "keepaway: a policy for another state layout" "${ka[@]}" --policy "$p4" --out "$tmp/k7"
else
  fail=$((fail + 1)); echo "FAIL: learn wrote no policy for 4 keepers"
fi
for d in k1 k2 k3 k4 k5 k6 k7; do
  if [ -e "$tmp/$d" ]; then fail=$((fail + 1)); echo "FAIL: $d written for bad input"; fi
done
# docs/parameters.md is the output of `params --markdown`: it must not go stale
docs="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/docs/parameters.md"
if [ -f "$docs" ]; then
  if diff <("$bin" params --markdown) <(sed -n '/^| key |/,$p' "$docs") >"$tmp/pdiff"; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1)); echo "FAIL: docs/parameters.md differs from 'keepaway3d params --markdown' (regenerate it):"; head -5 "$tmp/pdiff"
  fi
fi
echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]

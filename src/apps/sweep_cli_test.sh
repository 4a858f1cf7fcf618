#!/usr/bin/env bash
# `keepaway3d sweep` end to end: one small plan run in one process, as three
# shards (in a shuffled order) plus --merge, and on 2 MPI ranks gives
# byte-identical sweep.csv and summary.json; a lost cell and a killed run
# are finished by rerunning only the missing cells; a merge with a shard
# missing is refused and writes nothing.
# usage: sweep_cli_test.sh KEEPAWAY3D_BINARY HAVE_MPI(0|1) [MPIEXEC]
set -u
bin="$1"
have_mpi="${2:-0}"
mpiexec="${3:-}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
same() {  # same NAME DIR_A DIR_B: the compared files are byte-identical
  if cmp -s "$2/sweep.csv" "$3/sweep.csv" && cmp -s "$2/summary.json" "$3/summary.json" && [ -s "$2/sweep.csv" ]; then ok
  else bad "$1: sweep.csv or summary.json differ between $(basename "$2") and $(basename "$3")"; fi
}
cat >"$tmp/plan.toml" <<'PLAN'
command = "track"
seeds = [1, 2]
[options]
runs = 1
[grid]
"ekf.measurement_noise" = [0.0003, 0.001, 0.003]
PLAN
# one process
"$bin" sweep "$tmp/plan.toml" --out "$tmp/single" >"$tmp/single.log" 2>&1 || bad "single run: $(tail -1 "$tmp/single.log")"
n=$(ls "$tmp/single/cells" | grep -c -- '-s')
rows=$(($(wc -l <"$tmp/single/sweep.csv") - 1))
if [ "$n" -eq 6 ] && [ "$rows" -eq 6 ] && grep -q '"cells": 6' "$tmp/single/summary.json" && [ -s "$tmp/single/sweep_plot.csv" ]; then ok
else bad "single run: $n cells, $rows rows"; fi
# the contract of summary.json (DESIGN.md): per configuration the mean and CI of every headline, cells, seeds
if python3 - "$tmp/single/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["cells"] == 6 and s["seeds"] == [1, 2] and len(s["configurations"]) == 3
for c in s["configurations"]:
    assert c["cells"] == 2 and c["seeds"] == [1, 2] and "ekf.measurement_noise" in c["values"]
    for h in s["headlines"]:
        assert isinstance(c["headlines"][h]["mean"], float) and isinstance(c["headlines"][h]["ci95"], float), h
        assert c["headlines"][h]["n"] == 2
assert "wall_seconds" not in json.dumps(s)
PY
then ok; else bad "summary.json lacks what DESIGN.md asks of it"; fi
# three shards in a shuffled order; the merge is refused until the last is done
for i in 2 3; do "$bin" sweep "$tmp/plan.toml" --shard "$i/3" --out "$tmp/shards" >/dev/null 2>&1 || bad "shard $i/3"; done
"$bin" sweep "$tmp/plan.toml" --merge --out "$tmp/shards" >/dev/null 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && [ ! -e "$tmp/shards/sweep.csv" ] && [ ! -e "$tmp/shards/summary.json" ]; then ok
else bad "merge with shard 1/3 missing: exit $rc, $(cat "$tmp/err")"; fi
"$bin" sweep "$tmp/plan.toml" --shard 1/3 --out "$tmp/shards" >/dev/null 2>&1 || bad "shard 1/3"
"$bin" sweep "$tmp/plan.toml" --merge --out "$tmp/shards" >/dev/null 2>&1 || bad "merge of three shards"
same "three shards + merge" "$tmp/single" "$tmp/shards"
# two threads in one process
"$bin" sweep "$tmp/plan.toml" --threads 2 --out "$tmp/threads" >/dev/null 2>&1 || bad "--threads 2"
same "--threads 2" "$tmp/single" "$tmp/threads"
# MPI ranks (when built with MPI and mpirun is there)
if [ "$have_mpi" = 1 ] && [ -n "$mpiexec" ] && command -v "$mpiexec" >/dev/null 2>&1; then
  root=()
  [ "$(id -u)" -eq 0 ] && root=(--allow-run-as-root)
  # under AddressSanitizer, leak detection is off for this run only: OpenMPI's plugins leak at exit,
  # in modules unloaded by then, which a suppression cannot name (memory errors are still caught)
  if ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
     "$mpiexec" "${root[@]}" -n 2 --oversubscribe "$bin" sweep "$tmp/plan.toml" --mpi --out "$tmp/mpi" >"$tmp/mpi.log" 2>&1; then
    same "mpirun -n 2" "$tmp/single" "$tmp/mpi"
  else
    bad "mpirun -n 2: $(tail -3 "$tmp/mpi.log")"
  fi
elif [ "$have_mpi" = 0 ]; then
  "$bin" sweep "$tmp/plan.toml" --mpi --out "$tmp/nompi" >/dev/null 2>"$tmp/err"
  if [ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && [ ! -e "$tmp/nompi" ]; then ok; else bad "--mpi without MPI"; fi
else
  echo "sweep: $mpiexec not found, the MPI run is skipped"
fi
# a lost cell: only it runs again, and the merge is unchanged
cp "$tmp/single/summary.json" "$tmp/before.json"
rm -rf "$tmp/single/cells/c01-s2"
"$bin" sweep "$tmp/plan.toml" --out "$tmp/single" >"$tmp/resume.log" 2>&1
if grep -q 'ran 1 cells, 5 already done' "$tmp/resume.log" && cmp -s "$tmp/before.json" "$tmp/single/summary.json"; then ok
else bad "resume after a lost cell: $(head -1 "$tmp/resume.log")"; fi
# a run killed part way: the rerun runs only what is missing and ends the same
"$bin" sweep "$tmp/plan.toml" --out "$tmp/killed" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1500); do ls "$tmp"/killed/cells/*/cell.json >/dev/null 2>&1 && break; sleep 0.01; done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
done_before=$(ls "$tmp"/killed/cells/*/cell.json 2>/dev/null | wc -l)
"$bin" sweep "$tmp/plan.toml" --out "$tmp/killed" >"$tmp/killed.log" 2>&1 || bad "rerun after kill"
if grep -q "ran $((6 - done_before)) cells, $done_before already done" "$tmp/killed.log"; then ok
else bad "rerun after kill ($done_before cells were done): $(head -1 "$tmp/killed.log")"; fi
same "killed and rerun" "$tmp/single" "$tmp/killed"
if ls -a "$tmp/killed/cells" | grep -q '^\.tmp-'; then bad "a killed run's temporary directory is left after the merge"; else ok; fi
# --max-cells stops without merging; the next run finishes
"$bin" sweep "$tmp/plan.toml" --max-cells 2 --out "$tmp/limited" >"$tmp/limited.log" 2>&1
if grep -q 'ran 2 cells, 0 already done, 4 left' "$tmp/limited.log" && [ ! -e "$tmp/limited/sweep.csv" ]; then ok
else bad "--max-cells 2: $(head -1 "$tmp/limited.log")"; fi
"$bin" sweep "$tmp/plan.toml" --out "$tmp/limited" >/dev/null 2>&1
same "--max-cells then the rest" "$tmp/single" "$tmp/limited"
# a different plan in the same directory is refused, and changes nothing there
sed 's/seeds = \[1, 2\]/seeds = [1, 2, 3]/' "$tmp/plan.toml" >"$tmp/other.toml"
"$bin" sweep "$tmp/other.toml" --out "$tmp/single" >/dev/null 2>"$tmp/err"
if [ $? -eq 2 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && [ ! -e "$tmp/single/cells/c00-s3" ]; then ok
else bad "a different plan in a used directory"; fi
echo "sweep: $pass passed, $fail failed"
[ "$fail" -eq 0 ]

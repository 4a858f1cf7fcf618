#!/usr/bin/env bash
# The live Table I battery of docs/simspark.md: `simspark track --seconds S` with one standing
# robot, seeds 1-3, in real-time mode and in sync mode, then two robots in sync mode; each on a
# fresh private rcssserver3d (scripts/rcssserver3d.sh). Prints a table of the in-view and
# all-cycle errors and what each run counted.
#
#   scripts/live-table1.sh [--seconds 120] [--out out/live] [--modes "sync realtime"]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${KA_BIN:-$root/build/src/apps/keepaway3d}"  # KA_BIN: another build
seconds=120 out=out/live modes="sync realtime"
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift ;;
    --out) out=$2; shift ;;
    --modes) modes=$2; shift ;;
    *) echo "live-table1.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "live-table1.sh: build first (bash scripts/build.sh release)" >&2; exit 2; }
mkdir -p "$out"
run() {  # mode seed agents dir
  local flag=() pid ap mp
  [ "$1" = sync ] && flag=(--sync)
  read -r pid ap mp < <(bash "$root/scripts/rcssserver3d.sh" start "${flag[@]}")
  "$bin" simspark track "${flag[@]}" --port "$ap" --monitor-port "$mp" --seconds "$seconds" --seed "$2" \
    --agents "$3" --record "$4/record" --out "$4" > "$4.log" 2>&1 || echo "run $4 failed: $(tail -1 "$4.log")" >&2
  bash "$root/scripts/rcssserver3d.sh" stop "$pid"
}
for mode in $modes; do
  for seed in 1 2 3; do run "$mode" "$seed" 1 "$out/$mode-seed$seed"; done
done
run sync 1 2 "$out/sync-2agents"
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| run | tracker | in view x / y (mm) | all cycles x / y (mm) | in view | out-of-view share of sq. error | parse errors | bad See objects | falls | balls found / placed | search median / max (s) | speed (x real time) |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for d in sorted(os.listdir(out)):
    p = os.path.join(out, d, "summary.json")
    if not os.path.isfile(p): continue
    j = json.load(open(p))
    a = j["agents"]
    pe = sum(x["parse_errors"] for x in a); bo = sum(x["bad_see_objects"] for x in a)
    falls = j["falls"]
    bs = a[0].get("ball_search") or {}
    found = f'{bs.get("found", "-")} / {bs.get("placed", "-")}'
    srch = f'{bs.get("median_s", 0):.2f} / {bs.get("max_s", 0):.2f}' if bs.get("found") else "-"
    for t in ("naive", "ekf", "rolling-kf"):
        s = j["trackers"][t]
        print(f'| {d} | {t} | {1000*s["inview_mae_x_m"]:.1f} / {1000*s["inview_mae_y_m"]:.1f} | '
              f'{1000*s["mae_x_m"]:.1f} / {1000*s["mae_y_m"]:.1f} | {100*s["inview_fraction"]:.0f} % | '
              f'{100*s["outview_sq_error_share"]:.0f} % | {pe} | {bo} | {falls} | {found} | {srch} | {j["speed_x_realtime"]:.1f} |')
PY

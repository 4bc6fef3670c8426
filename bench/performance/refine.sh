#!/usr/bin/env bash
# How long `refine` takes to answer every flag: of the default case (1 warm-up + 1 revolution, 1°,
# 0.25 mm) and of a 2 x 2 sweep of the default bit at 0.5 mm and 2° (ROP 10 / 30 m/h, RPM 60 /
# 120), each with its plan, flag counts, exact runs and the loads before and after.
#   bench/performance/refine.sh BUILD_DIR [OUT_DIR]
set -euo pipefail
source "$(dirname "$0")/../lib.bash"
bench_folders "bench/performance/refine.sh BUILD_DIR [OUT_DIR]" "$@"

seconds() {  # the command's wall time, s
  local start=$(date +%s%N)
  "$@" > /dev/null
  awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }'
}
report() {  # a refined.json, as one line per result
  /usr/bin/python3 - "$@" <<'PY'
import json, sys
for path in sys.argv[1:]:
    r = json.load(open(path))
    plan, loads = r["plan"], r["loads"]
    runs = ", ".join(f"{run['wall_time_s']:.0f} s" for run in plan["runs"])
    wob = (loads["voxel"]["wob_N"]["mean"], loads["refined"]["wob_N"]["mean"])
    print(f"  {path}: {len(r['flags'])} flags, {r['real_flags']} real; {plan['kind']}: {len(plan['runs'])} runs ({runs}); "
          f"mean WOB {wob[0]:.1f} -> {wob[1]:.1f} N")
PY
}

[ -f "$work/default/summary.json" ] || "$bitsim" simulate --quiet --out "$work/default"
echo "default case: refine $(seconds "$bitsim" refine "$work/default" --out "$work/default-refined" --quiet) s"
report "$work/default-refined/refined.json"

[ -f "$work/sweep/sweep.csv" ] || "$bitsim" sweep --set voxel.size=0.5 --set run.step_deg=2 --grid motion.rop=10,30 \
  --grid motion.rpm=60,120 --quiet --out "$work/sweep"
echo "2 x 2 sweep: refine $(seconds "$bitsim" refine "$work/sweep" --out "$work/sweep-refined" --quiet) s"
report "$work/sweep-refined"/sets/*/refined.json

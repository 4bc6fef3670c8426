#!/usr/bin/env bash
# How long `bitsim report` takes and how big its page is: the default case's result (1 warm-up +
# 1 revolution), with and without the PNG figures, and a 100-set sweep (single cutter, 10 RPM x
# 10 ROP, coarse) as its rubbing curves. Median of 3 runs each.
#   bench/performance/report.sh BUILD_DIR [OUT_DIR]
set -euo pipefail
source "$(dirname "$0")/../lib.bash"
bench_folders "bench/performance/report.sh BUILD_DIR [OUT_DIR]" "$@"

[ -f "$work/default/summary.json" ] || "$bitsim" simulate --quiet --out "$work/default"
[ -f "$work/sweep100/sweep.csv" ] || "$bitsim" sweep "$root/examples/single-cutter-helix.json" --set voxel.size=1 \
  --set run.warmup_revolutions=0 --set run.revolutions=0.1 --set run.step_deg=6 \
  --grid motion.rpm=60:150:10 --grid motion.rop=5:50:10 --quiet --out "$work/sweep100"

median_of_3() {  # label, then the command
  local label="$1" times=()
  shift
  for _ in 1 2 3; do
    local start=$(date +%s%N)
    "$@" > /dev/null
    times+=("$(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { printf "%.2f", (b - a) / 1e9 }')")
  done
  echo "$label: median $(printf '%s\n' "${times[@]}" | sort -g | sed -n 2p) s (${times[*]})"
}
median_of_3 "default case, no figures" "$bitsim" report "$work/default" --no-figures --out "$work/report-default"
echo "  index.html $(stat -c %s "$work/report-default/index.html") bytes, report.json $(stat -c %s "$work/report-default/report.json") bytes"
median_of_3 "default case, with figures" "$bitsim" report "$work/default" --out "$work/report-default"
echo "  $(ls "$work/report-default/figures" | wc -l) figures"
median_of_3 "100-set sweep, no figures" "$bitsim" report "$work/sweep100" --no-figures --out "$work/report-sweep"
median_of_3 "100-set sweep, with figures" "$bitsim" report "$work/sweep100" --out "$work/report-sweep"

#!/usr/bin/env bash
# How fast a sweep screens parameter sets: a 100-set grid of the default bit (10 speeds x 10
# rates of penetration, 60-195 rpm and 10-28 m/h; 1 warm-up + 1 revolution, 2-degree steps, 0.5 mm voxels), run RUNS
# times (default 3) from scratch; prints each run's wall time and its sets' phases, and the median,
# with the machine.
#   bench/performance/sweep_speed.sh BUILD_DIR [RUNS] [JOBS]
set -euo pipefail
build="${1:?usage: bench/performance/sweep_speed.sh BUILD_DIR [RUNS] [JOBS]}"
runs="${2:-3}"
jobs="${3:-$(nproc)}"
bitsim="$build/tools/bitsim"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

source "$(dirname "$0")/../lib.bash"
bench_machine
echo "bitsim $("$bitsim" --version | awk '{ print $2 }'), --jobs $jobs"
times=()
for run in $(seq "$runs"); do
  rm -rf "$work/sweep"
  start=$(date +%s%N)
  "$bitsim" sweep --grid motion.rpm=60:195:10 --grid motion.rop=10:28:10 --set run.step_deg=2 --set voxel.size=0.5 \
    --jobs "$jobs" --out "$work/sweep" --quiet
  seconds=$(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { printf "%.3f", (b - a) / 1e9 }')
  sets=$(($(wc -l < "$work/sweep/sweep.csv") - 1))
  ok=$(grep -c ',ok,' "$work/sweep/sweep.csv" || true)
  awk -v r="$run" -v n="$sets" -v k="$ok" -v s="$seconds" \
    'BEGIN { printf "run %d: %d sets (%d ok) in %.1f s (%.2f s per set)\n", r, n, k, s, s / n }'
  # Where the sets' time went: each phase summed over the sets (each set runs on its share of
  # the cores, so the sums over the jobs come to about the wall time).
  /usr/bin/python3 - "$work/sweep/sets" "$jobs" <<'PY'
import json, pathlib, sys
totals = {}
for summary in sorted(pathlib.Path(sys.argv[1]).glob("*/summary.json")):
    for phase, seconds in json.loads(summary.read_text())["phase_times_s"].items():
        totals[phase] = totals.get(phase, 0.0) + seconds
print("  phases summed over the sets, / jobs: " +
      ", ".join(f"{phase} {seconds / int(sys.argv[2]):.1f} s" for phase, seconds in totals.items()))
PY
  times+=("$seconds")
done
printf '%s\n' "${times[@]}" | sort -g | awk -v n="$runs" '{ t[NR] = $1 }
  END { m = (NR % 2) ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2; printf "median of %d: %.1f s (%.1f min)\n", n, m, m / 60 }'
du -sh "$work/sweep" | awk '{ print "disk: " $1 " for the last run'"'"'s folder" }'

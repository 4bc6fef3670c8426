#!/usr/bin/env bash
# The engines side by side on whole measured revolutions after a warm-up: the default case (1 + 1
# revolutions at 1 deg, the defaults of both engines) and the 8.75 in deep-cone bit on its bent
# motor (examples/case1-motor-deep-cone.json at 1 + 4 revolutions and 3 deg). Each case runs once on each engine;
# bench/accuracy/compare_results.py prints the bit loads and their shares, the cutters' removed
# volume and depth of cut, and the contact parts, voxel against exact.
#   bench/accuracy/whole_revolutions.sh BUILD_DIR [OUT_DIR]
# OUT_DIR (default: a temporary folder, removed at the end) keeps both engines' results.
set -euo pipefail
source "$(dirname "$0")/../lib.bash"
bench_folders "bench/accuracy/whole_revolutions.sh BUILD_DIR [OUT_DIR]" "$@"

run_case() {  # name, then simulate's arguments
  local name="$1"
  shift
  for engine in brep voxel; do
    [ -f "$work/$name-$engine/summary.json" ] && continue  # kept from an earlier run into OUT_DIR
    start=$(date +%s%N)
    "$bitsim" simulate "$@" --engine "$engine" --quiet --out "$work/$name-$engine"  # set -e stops on a failure
    echo "$name on $engine: $(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }') s"
  done
  echo
  echo "### $name"
  /usr/bin/python3 "$root/bench/accuracy/compare_results.py" "$work/$name-voxel" "$work/$name-brep"
  echo
}

run_case default
run_case motor "$root/examples/case1-motor-deep-cone.json" --set run.step_deg=3 \
  --set run.warmup_revolutions=1 --set run.revolutions=4

#!/usr/bin/env bash
# The paper's three case studies, rerun from examples/ as the README gives them, and their
# table (case_studies.py): the cone cutters' cyclic loading on a bent motor with a deep and a
# shallow cone (#1), one cutter's substrate rubbing and its redesign (#2), and the blade tops'
# rubbing over a ROP sweep of the 222 mm bit (#3).
#   bench/case-studies/run.sh BUILD_DIR [OUT_DIR]
# OUT_DIR (default: a temporary folder, removed at the end) keeps every result; results already
# in it are not run again.
set -euo pipefail
source "$(dirname "$0")/../lib.bash"
bench_folders "bench/case-studies/run.sh BUILD_DIR [OUT_DIR]" "$@"

timed() {  # name, then the command
  local name="$1" start
  shift
  start=$(date +%s%N)
  "$@"  # set -e stops on a failure
  echo "$name: $(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }') s"
}

for case in case1-motor-deep-cone case1-motor-shallow-cone case2-substrate-rubbing case2-substrate-rubbing-redesign; do
  [ -f "$work/$case/summary.json" ] || timed "$case" "$bitsim" simulate "$root/examples/$case.json" --quiet --out "$work/$case"
done
# Case #3: the 222 mm bit on a vertical helix at 120 rpm, the ROP from 20 to 300 m/h.
timed "case3 sweep" "$bitsim" sweep --set bit.template=pdc-8.75in-7blade-deep-cone --set motion.rpm=120 \
  --grid motion.rop=20,24,26,28,30,32,36,40,48,60,80,120,200,300 --quiet --out "$work/case3-rop-sweep"
echo
/usr/bin/python3 "$root/bench/case-studies/case_studies.py" "$work"

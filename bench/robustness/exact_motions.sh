#!/usr/bin/env bash
# How robust the exact engine is: every example config (a motion of each type, layered rock, a
# table motion) run on it at coarse steps, beside the voxel engine on the same steps. Prints per
# case whether the exact run completed (or its one-line error), its removed volume against the
# voxel engine's, and both wall times, with the machine.
#   bench/robustness/exact_motions.sh BUILD_DIR [CASE.json ...]
set -uo pipefail
build="${1:?usage: bench/robustness/exact_motions.sh BUILD_DIR [CASE.json ...]}"
shift
root="$(cd "$(dirname "$0")/../.." && pwd)"
bitsim="$build/tools/bitsim"
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=("$root"/examples/*.json)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Coarse enough to run every case in minutes: 6-degree steps, one warm-up and one measured
# revolution, the exact engine's facets at 0.05 mm, 0.5 mm voxels.
coarse=(--set run.step_deg=6 --set run.warmup_revolutions=1 --set run.revolutions=1 --set brep.tolerance=0.05
        --set voxel.size=0.5)

source "$(dirname "$0")/../lib.bash"
bench_machine
echo "bitsim $("$bitsim" --version | awk '{ print $2 }'), $(date -u +%Y-%m-%d)"
printf '%-24s %-9s %14s %14s %9s %9s %9s\n' case exact "exact mm3" "voxel mm3" "voxel %" "exact s" "voxel s"
seconds_of() { local start=$(date +%s%N); "$@"; local status=$?; awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { printf "%.1f", (b - a) / 1e9 }'; return $status; }
for config in "${cases[@]}"; do
  name=$(basename "$config" .json)
  settings=("${coarse[@]}")
  # A linear pass is one measured pass: its step is a distance, its revolutions mean nothing.
  grep -q '"linear"' "$config" && settings=(--set brep.tolerance=0.05 --set voxel.size=0.5)
  exact_s=$(seconds_of "$bitsim" simulate "$config" "${settings[@]}" --engine brep --quiet --out "$work/$name-brep" \
            2> "$work/$name-brep.err")
  status=$?
  voxel_s=$(seconds_of "$bitsim" simulate "$config" "${settings[@]}" --quiet --out "$work/$name-voxel" 2> /dev/null)
  if [ $status -ne 0 ] || [ ! -f "$work/$name-brep/summary.json" ]; then
    printf '%-24s %-9s %s\n' "$name" "failed" "$(head -n 1 "$work/$name-brep.err")"
    continue
  fi
  /usr/bin/python3 - "$name" "$work/$name-brep/summary.json" "$work/$name-voxel/summary.json" "$exact_s" "$voxel_s" <<'EOF'
import json, sys
name, exact_path, voxel_path, exact_s, voxel_s = sys.argv[1:]
exact, voxel = json.load(open(exact_path)), json.load(open(voxel_path))
e, v = exact["removed_volume_mm3"], voxel["removed_volume_mm3"]
diff = 100 * (v / e - 1) if e else float("nan")
print(f"{name:<24} {'ok':<9} {e:14.1f} {v:14.1f} {diff:9.3f} {float(exact_s):9.1f} {float(voxel_s):9.1f}")
EOF
done

#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default case: the built-in 8.5 in 6-blade bit,
# helix at 20 m/h and 120 rpm, 1 warm-up + 1 measured revolution, 0.25 mm voxels.
# Results go to results/default/ (or the folder given as $1).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-$root/results/default}"
"$root/scripts/build.sh"
bitsim="$root/build/tools/bitsim"

mkdir -p "$out"
"$bitsim" bit --export "$out/bit.stl" > "$out/cutters.txt.partial"
mv "$out/cutters.txt.partial" "$out/cutters.txt"
"$bitsim" simulate --out "$out"
echo "results in $out: summary.json, steps.csv, cutters.csv, contacts.csv, bit_rubbing.vtp, bit_rubbing.ply, bit.stl, cutters.txt"

#!/usr/bin/env bash
# Builds the `sanitize-ci` preset (ASan + UBSan; the exact engine's CGAL units as the release
# build compiles them, which ccache then gives back) and runs the core, voxel, fuzz-corpus and
# command-line tests under it, as CI does after the suite (docs/design.md, "Tests and
# benchmarks"). A sanitizer report fails the test it stops. Run it after scripts/test.sh.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/setup.sh"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"  # as scripts/build.sh
cd "$root"
cmake --preset sanitize-ci >/dev/null
cmake --build build-sanitize-ci -j "${BITSIM_JOBS:-2}" \
  --target bitsim_core_tests bitsim_voxel_tests bitsim mesh_summary bitsim_fuzz_replays
cd build-sanitize-ci
ctest --output-on-failure -j "${BITSIM_JOBS:-2}" -L '^(core|voxel|fuzz|cli)$'

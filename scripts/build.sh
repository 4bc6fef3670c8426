#!/usr/bin/env bash
# Configures and builds bitsim (Release) in build/. Two jobs: a CGAL translation unit needs ~3 GB.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/setup.sh"
# ccache hashes paths under the checkout as relative ones, so another clone of the same sources
# (CI's) compiles from the cache.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j "${BITSIM_JOBS:-2}"

#!/usr/bin/env bash
# Installs the Debian packages bitsim builds with, only those that are missing.
# Run as root on Debian 12 (or with sudo available). Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libtbb-dev libopenvdb-dev libboost-iostreams-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libjs-chart.js          # Chart.js, embedded into `bitsim report`'s page at build time
  libjs-three             # three.js, the same, for the page's 3D view of where the bit rubbed
  chromium                # the tests open the report page in it, headless
  slurm-wlm munge         # the test cli.slurm runs the sweep recipe on a one-node Slurm it starts
  python3-jsonschema      # the test cli.schema checks the examples against `config --json-schema`
  pybind11-dev python3-dev python3-numpy  # `import bitsim` (python/): its tables are NumPy arrays
  python3-matplotlib      # the README's Python example plots a cutter graph (test python.example)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

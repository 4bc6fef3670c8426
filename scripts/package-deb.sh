#!/usr/bin/env bash
# Builds the Debian package build/bitsim_<version>_<arch>.deb (CPack): the binary, the man page,
# the libraries with their headers and CMake package, the examples. Install it with
#   apt-get install ./build/bitsim_*.deb
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/setup.sh"
missing=()
for p in help2man dpkg-dev file; do  # the man page; dpkg-shlibdeps and file for the dependencies
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
"$root/scripts/build.sh"
cd "$root/build"
cpack -G DEB

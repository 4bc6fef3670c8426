# Shared by the bench scripts (source it after `set -euo pipefail`).

# The machine a measurement was taken on: cores, CPU model, memory.
bench_machine() {
  echo "machine: $(nproc) cores, $(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -n 1), $(free -g | awk '/^Mem/ { print $2 }') GiB"
}

# `bench_folders USAGE BUILD_DIR [OUT_DIR]`: sets build, root (the checkout), bitsim and work, the
# folder results go to: OUT_DIR, made when missing, or a temporary folder removed at the end.
# Then prints the machine, bitsim's version and the date.
bench_folders() {
  local usage="$1"
  build="${2:?usage: $usage}"
  root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  bitsim="$build/tools/bitsim"
  if [ $# -ge 3 ]; then
    work="$3"
    mkdir -p "$work"
  else
    work="$(mktemp -d)"
    trap 'rm -rf "$work"' EXIT
  fi
  bench_machine
  echo "bitsim $("$bitsim" --version | awk '{ print $2 }'), $(date -u +%Y-%m-%d)"
}

#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz) for a set time each, one after another, and prints a
# table: target, seconds, inputs run, inputs a second, coverage, corpus size, defects found.
#
#   bench/fuzz/run.sh [SECONDS_PER_TARGET=400] [TARGET...]
#
# Builds the `fuzz` preset (clang, ASan + UBSan) into build-fuzz/ first. Each target starts from
# its corpus in tests/fuzz/corpus/<target>/ and grows a copy under $BITSIM_FUZZ_OUT (default
# /tmp/bitsim-fuzz): the repository's corpus changes only when you copy inputs back. A defect
# (crash, sanitizer report, an exception other than InputError, a 10 s hang, 2 GB of memory)
# leaves its input as $BITSIM_FUZZ_OUT/<target>/defect-*; the script then exits 1.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
seconds="${1:-400}"
shift || true
targets=("$@")
out="${BITSIM_FUZZ_OUT:-/tmp/bitsim-fuzz}"

if ! command -v clang++ >/dev/null; then  # Debian's clang brings libFuzzer
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang
fi
cmake --preset fuzz -S "$root" >/dev/null
cmake --build "$root/build-fuzz" -j "${BITSIM_JOBS:-2}" >/dev/null
if [ ${#targets[@]} -eq 0 ]; then  # every target tests/fuzz/CMakeLists.txt makes
  for binary in "$root"/build-fuzz/tests/fuzz/fuzz_*; do targets+=("${binary##*/fuzz_}"); done
fi

defects=0
printf '%-11s %7s %11s %8s %6s %7s %7s\n' target seconds inputs per_s cov corpus defects
for t in "${targets[@]}"; do
  work="$out/$t"
  rm -rf "$work"
  mkdir -p "$work/corpus"
  cp "$root/tests/fuzz/corpus/$t/"* "$work/corpus/"
  log="$work/fuzz.log"
  start=$(date +%s)
  set +e
  "$root/build-fuzz/tests/fuzz/fuzz_$t" "$work/corpus" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$work/defect-" -print_final_stats=1 >"$log" 2>&1
  status=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  found=$(find "$work" -maxdepth 1 -name 'defect-*' | wc -l)
  if [ "$status" -ne 0 ] && [ "$found" -eq 0 ]; then found=1; fi
  defects=$((defects + found))
  printf '%-11s %7s %11s %8s %6s %7s %7s\n' "$t" "$elapsed" "${runs:-?}" "$(( ${runs:-0} / (elapsed > 0 ? elapsed : 1) ))" \
    "${cov:-?}" "$(ls "$work/corpus" | wc -l)" "$found"
done
if [ "$defects" -ne 0 ]; then
  echo "run.sh: $defects defect(s); inputs and logs under $out" >&2
  exit 1
fi

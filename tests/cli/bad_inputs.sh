# The catalogue of bad inputs (tests/bad_inputs/catalogue.tsv): every row's command exits with
# its code (2 for bad input, 1 for a run that fails) and prints one line on stderr matching its
# pattern, under a 4 GB memory cap and a minute's time, never a crash, a hang or a result.
source "$(dirname "$0")/lib.bash"

catalogue="$SOURCE_DIR/tests/bad_inputs"
# AddressSanitizer reserves terabytes of address space up front, which an address-space cap
# forbids; a sanitized bitsim is capped by its resident memory instead (the run guard's rows give
# run.max_memory or ask for more than any machine has, so neither cap decides a row).
memory_cap=(prlimit --as=4000000000)
if [[ "$(ldd "$BITSIM")" == *libasan* ]]; then  # not `| grep -q`: its early exit fails the pipe
  memory_cap=(env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}hard_rss_limit_mb=4000")
fi
failures=0 count=0
while IFS=$'\t' read -r name code pattern arguments; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  count=$((count + 1))
  arguments="${arguments//\{in\}/$catalogue}"
  arguments="${arguments//\{work\}/$WORK/$name}"
  eval "set -- $arguments"
  status=0
  "${memory_cap[@]}" timeout 60 "$BITSIM" "$@" > "$WORK/stdout" 2> "$WORK/stderr" < /dev/null || status=$?
  problem=""
  if [ "$status" -ne "$code" ]; then
    problem="exited $status, expected $code"
  elif [ "$(wc -l < "$WORK/stderr")" -ne 1 ]; then
    problem="printed $(wc -l < "$WORK/stderr") lines on stderr"
  elif ! grep -Eq -- "$pattern" "$WORK/stderr"; then
    problem="stderr does not match '$pattern'"
  elif [ -e "$WORK/$name/summary.json" ]; then
    problem="left a result"
  fi
  if [ -n "$problem" ]; then
    echo "FAIL: $name: $problem: $(head -c 400 "$WORK/stderr")" >&2
    failures=$((failures + 1))
  fi
done < "$catalogue/catalogue.tsv"
[ "$count" -ge 250 ] || fail "the catalogue has $count cases, fewer than 250"
[ "$failures" -eq 0 ] || fail "$failures of $count bad inputs were not refused as the catalogue says"
echo "$count passed, 0 failed"

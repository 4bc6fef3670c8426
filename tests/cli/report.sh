# `bitsim report`: the page of two results folders and a sweep opens in headless Chromium without a console
# error and draws something; its files are what the command says; bad input is refused.
source "$(dirname "$0")/lib.bash"

quick=(--quiet --set voxel.size=1 --set run.step_deg=6 --set run.warmup_revolutions=0.5 --set run.revolutions=0.5)
"$BITSIM" simulate "$SOURCE_DIR/examples/case2-substrate-rubbing.json" "${quick[@]}" --out "$WORK/before"
"$BITSIM" simulate "$SOURCE_DIR/examples/case2-substrate-rubbing-redesign.json" "${quick[@]}" --out "$WORK/after"
"$BITSIM" sweep "$SOURCE_DIR/examples/case2-substrate-rubbing.json" "${quick[@]}" --grid bit.cutters.0.back_rake=0,5,10 \
  --out "$WORK/rake"
"$BITSIM" report "$WORK/before" "$WORK/after" "$WORK/rake" --out "$WORK/report" > "$WORK/out.txt"
grep -q "wrote $WORK/report/index.html and $WORK/report/report.json" "$WORK/out.txt" || fail "$(cat "$WORK/out.txt")"
[ -s "$WORK/report/report.json" ] || fail "no report.json"
grep -qE 'https?://' "$WORK/report/index.html" && fail "the page names a web address"

expect_exit 2 "nowhere: no such results folder" -- "$BITSIM" report "$WORK/nowhere" --out "$WORK/r2"
mkdir -p "$WORK/empty"
expect_exit 2 "empty: not a complete results folder \(no summary.json\)" -- "$BITSIM" report "$WORK/empty" --out "$WORK/r3"

browser="$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)"
if [ -z "$browser" ]; then
  grep -q "figures: no Chromium found, none written" "$WORK/out.txt" || fail "$(cat "$WORK/out.txt")"
  echo "SKIPPED: chromium is not installed (scripts/setup.sh installs it): the page was not opened"
  exit 77
fi
# Every chart as a PNG: 11 per result and its 3D rubbing map, the spider graph, 2 per sweep.
[ "$(ls "$WORK/report/figures" | wc -l)" -eq 27 ] || fail "figures: $(ls "$WORK/report/figures" | tr '\n' ' ')"
grep -q "figures: 27 written in $WORK/report/figures" "$WORK/out.txt" || fail "$(cat "$WORK/out.txt")"
# The 3D view drew the bit: its PNG is far from a blank canvas's few kB.
[ "$(stat -c %s "$WORK/report/figures/result-1-rubbing-map.png")" -gt 30000 ] || fail "the rubbing map looks blank"
for png in "$WORK/report/figures/"*.png; do
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "$png is not a PNG"
done
page="file://$WORK/report/index.html"
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --enable-logging=stderr --v=0 --virtual-time-budget=5000 \
  --dump-dom "$page" > "$WORK/dom.html" 2> "$WORK/console.txt" || fail "chromium failed: $(tail -n 3 "$WORK/console.txt")"
if grep -E 'CONSOLE' "$WORK/console.txt" | grep -Eiq 'error|uncaught|refused'; then
  fail "the page logged: $(grep CONSOLE "$WORK/console.txt" | head -n 3)"
fi
# The page's script ran to its end: it marks the body when every chart is made.
grep -q 'data-drawn="yes"' "$WORK/dom.html" || fail "the page's script did not run to its end"
# The script ran: every section's headings are in the page it built.
for heading in "Sweep $WORK/rake" "rank the sets by" "Designs side by side" "Cutter graph" "Load swing" "Bit loads over time" "Dynamic curves" "Rubbing" "Where the bit rubbed"; do
  grep -q "$heading" "$WORK/dom.html" || fail "the page has no '$heading'"
done
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1200,2400 \
  --virtual-time-budget=5000 --screenshot="$WORK/page.png" "$page" > /dev/null 2>&1 || fail "no screenshot"
# A blank page of that size compresses to a few kB; drawn charts to far more.
[ "$(stat -c %s "$WORK/page.png")" -gt 100000 ] || fail "the screenshot looks blank ($(stat -c %s "$WORK/page.png") bytes)"
echo "1 passed, 0 failed"

# `bitsim compare` on a short straight cut of a flat-faced cutter: both engines run, each into
# its own results folder, and compare.json puts their section beside the closed form, within
# the accuracy the engines are held to (exact: 0.5 % of the circle; voxel: 2 % of the exact).
source "$(dirname "$0")/lib.bash"

"$BITSIM" compare "$SOURCE_DIR/examples/linear-2mm.json" --set voxel.size=0.25 --set motion.length=6mm \
  --set run.step_mm=0.5 --out "$WORK/compare" > "$WORK/table.txt"
for engine in voxel brep; do
  [ -s "$WORK/compare/$engine/summary.json" ] || fail "no $engine results folder"
  grep -q "\"engine\": \"$engine\"" "$WORK/compare/$engine/summary.json" || fail "$engine folder holds another engine's run"
done
json="$WORK/compare/compare.json"
# row_value QUANTITY FIELD: a field of a compare.json row (written with 2-space indents).
row_value() {
  sed -n "/\"quantity\": \"$1\"/,/\"unit\"/p" "$json" | sed -n "s/^ *\"$2\": \\([-0-9.eE+]*\\),\$/\\1/p"
}
voxel="$(row_value "cutter 1 mean section" voxel)"
brep="$(row_value "cutter 1 mean section" brep)"
form="$(row_value "cutter 1 mean section" closed_form)"
awk -v v="$voxel" -v b="$brep" -v f="$form" 'BEGIN {
  if (f == "" || f < 14.5059 || f > 14.5061) { print "closed form " f ", expected 14.5060 mm2"; exit 1 }
  e = (b - f) / f; if (e < 0) e = -e; if (e > 0.005) { print "brep " b " off the circle by " e; exit 1 }
  d = (v - b) / b; if (d < 0) d = -d; if (d > 0.02) { print "voxel " v " off brep by " d; exit 1 } }' ||
  fail "sections: voxel $voxel, brep $brep, closed form $form"
grep -q '"wall_time_s": {' "$json" || fail "compare.json has no wall times"
grep -Eq "^cutter 1 mean section +$(printf '%.6g' "$voxel") " "$WORK/table.txt" || fail "table: $(cat "$WORK/table.txt")"
grep -q "^wall time: voxel .* s, brep .* s" "$WORK/table.txt" || fail "table has no wall times"

# A typo fails before either engine runs.
expect_exit 2 "motion.rmp .*unknown key" -- "$BITSIM" compare --set motion.rmp=10 --out "$WORK/bad"
[ ! -e "$WORK/bad" ] || fail "a refused compare left a folder"
echo "1 passed, 0 failed"

# CAD import: a template exported with its bit file imports back to the same cutters; a broken
# mesh in a bit file is refused naming the part and the defect.
source "$(dirname "$0")/lib.bash"

"$BITSIM" bit --export "$WORK/bit.obj" --bit-file "$WORK/bit.json" > "$WORK/generated.txt"
"$BITSIM" bit --set bit.file="$WORK/bit.json" > "$WORK/imported.txt"
# Every column but the table's shape and the exposure: id, blade, row, radius, height, profile
# angle, back and side rake, diameter and reach; the exposure, read off the blade's mesh, whose
# top lies on chords of the profile, to 0.03 mm.
columns() { awk '$1 ~ /^[0-9]+$/ && $2 ~ /^[0-9]+$/ { $NF = ""; $10 = ""; print }' "$1"; }
exposures() { awk '$1 ~ /^[0-9]+$/ && $2 ~ /^[0-9]+$/ { print $10 }' "$1"; }
columns "$WORK/generated.txt" > "$WORK/a"
columns "$WORK/imported.txt" > "$WORK/b"
paste <(exposures "$WORK/generated.txt") <(exposures "$WORK/imported.txt") |
  awk '$2 == "-" { print "cutter " NR ": no exposure read"; bad = 1 }
       $2 != "-" && ($2 - $1 > 0.03 || $1 - $2 > 0.03) { print "cutter " NR ": exposure " $1 " generated, " $2 " imported"; bad = 1 }
       END { exit bad }' \
  || fail "imported exposures differ from the generated ones"
[ "$(wc -l < "$WORK/a")" -eq 38 ] || fail "expected 38 cutters, got $(wc -l < "$WORK/a")"
diff "$WORK/a" "$WORK/b" || fail "imported cutters differ from the generated ones"
head -n 1 "$WORK/imported.txt" | grep -q "diameter 215.9 mm, 6 blades, 38 cutters, reach radius 107.95 mm" \
  || fail "imported bit summary: $(head -n 1 "$WORK/imported.txt")"

# The imported cutters are taken as the chamfered cylinders they are: the voxel engine sweeps
# them and removes what it removes for the generated bit.
quick=(--quiet --set voxel.size=1 --set run.warmup_revolutions=0 --set run.revolutions=0.1)
"$BITSIM" simulate "${quick[@]}" --out "$WORK/generated" > /dev/null
"$BITSIM" simulate "${quick[@]}" --set bit.file="$WORK/bit.json" --out "$WORK/imported" > /dev/null
volume() { grep -m1 '"removed_volume_mm3"' "$1/summary.json"; }
[ -n "$(volume "$WORK/generated")" ] || fail "no removed volume in the generated bit's summary"
[ "$(volume "$WORK/generated")" = "$(volume "$WORK/imported")" ] \
  || fail "imported bit removed $(volume "$WORK/imported"), generated $(volume "$WORK/generated")"
# A cutter whose given axis is about 3 degrees off its table's (the first cutter's axis, its
# x component changed by 0.05), as when a table is turned and its axis left: refused, giving the
# face centre and axis of the table's mesh.
first_x=$(grep -m1 -A1 '"axis"' "$WORK/bit.json" | tail -n 1 | tr -d ' ,')
awk -v x="$first_x" 'done == 0 && index($0, x) { sub(x, x - 0.05); done = 1 } { print }' "$WORK/bit.json" > "$WORK/tilted.json"
cmp -s "$WORK/bit.json" "$WORK/tilted.json" && fail "could not tilt the first cutter's axis"
expect_exit 2 "tilted.json: parts\[[0-9]+\].face_centre: the table mesh is a cylinder whose face is centred at \(.*\) with axis \(.*\), .* away and .* deg off: give those as face_centre and axis" -- \
  "$BITSIM" bit --set bit.file="$WORK/tilted.json"
# The same cutter's face centre pushed 0.5 mm into its table: a dent, so neither a cylinder nor
# convex: refused, saying where.
read -r ax ay az <<< "$(grep -m1 -A3 '"axis"' "$WORK/bit.json" | tail -n 3 | tr -d ' ,' | tr '\n' ' ')"
awk -v ax="$ax" -v ay="$ay" -v az="$az" '/^o / { table = ($2 == "cutter_b1_01") }
  table && /^v / && !done { $2 -= 0.5 * ax; $3 -= 0.5 * ay; $4 -= 0.5 * az; done = 1 } { print }' \
  "$WORK/bit.obj" > "$WORK/dented.obj"
sed 's/"bit.obj"/"dented.obj"/' "$WORK/bit.json" > "$WORK/dented.json"
expect_exit 2 "cutting part 'cutter_b1_01' is not a chamfered cylinder \(.* mm off .*; nor a union of convex closed shells: the mesh is not convex: vertex .* lies .* mm in front of the plane of the triangle at .*\); the voxel engine sweeps only convex pieces" -- \
  "$BITSIM" simulate "${quick[@]}" --set bit.file="$WORK/dented.json" --out "$WORK/dented"

# A gauge pad with one triangle missing.
awk 'BEGIN { skip = 0 } /^o gauge_2/ { skip = 1 } skip == 1 && /^f / { skip = 2; next } { print }' "$WORK/bit.obj" > "$WORK/broken.obj"
sed 's/"bit.obj"/"broken.obj"/' "$WORK/bit.json" > "$WORK/broken.json"
expect_exit 2 "broken.json: part 'gauge_2': not closed: 3 boundary edges" -- "$BITSIM" bit --set bit.file="$WORK/broken.json"
# A part naming a group the mesh does not have.
sed 's/"group": "gauge_2"/"group": "gauge_9"/' "$WORK/bit.json" > "$WORK/nogroup.json"
expect_exit 2 "nogroup.json: parts\[[0-9]+\].group: no group named 'gauge_9'" -- "$BITSIM" bit --set bit.file="$WORK/nogroup.json"
# Template overrides and cutter edits make no sense for a bit file.
expect_exit 2 "bit.cutters \(from --set\): edits a template's cutters and cannot be used with bit.file" -- \
  "$BITSIM" bit --set bit.file="$WORK/bit.json" --set 'bit.cutters=[{"id": 1, "back_rake": 10}]'

expect_exit 2 "bit.cutter.diameter.*cannot be used with bit.file" -- "$BITSIM" bit --set bit.file="$WORK/bit.json" --set bit.cutter.diameter=13

# A CAD bit's resolved config, whose template keys are null, reads back; so refine can read the
# result's summary and re-run one flag.
"$BITSIM" config --set bit.file="$WORK/bit.json" > "$WORK/resolved.json"
"$BITSIM" simulate "$WORK/resolved.json" "${quick[@]}" --out "$WORK/from-resolved" > /dev/null || fail "a CAD bit's resolved config does not run"
cmp <(volume "$WORK/imported") <(volume "$WORK/from-resolved") || fail "the resolved config removes other rock than the bit file"
"$BITSIM" refine "$WORK/from-resolved" --top 1 --out "$WORK/refined" > /dev/null || fail "refine of a CAD bit's result"
[ -f "$WORK/refined/refined.json" ] || fail "refine of a CAD bit's result wrote no refined.json"
echo "1 passed, 0 failed"

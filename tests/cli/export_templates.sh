# `bitsim bit --export` writes every template as closed, outward shells of the right diameter,
# in each mesh format, read back by an independent reader.
source "$(dirname "$0")/lib.bash"

check() {  # template format diameter
  local t="$1" ext="$2" d="$3"
  "$BITSIM" bit --set bit.template="$t" --export "$WORK/$t.$ext" > "$WORK/$t.txt"
  local summary
  summary="$("$MESH_SUMMARY" "$WORK/$t.$ext" | tail -n 1)"
  local cutters blades
  cutters="$(sed -n 's/.* \([0-9]*\) cutters.*/\1/p' "$WORK/$t.txt")"
  blades="$(sed -n 's/.* \([0-9]*\) blades.*/\1/p' "$WORK/$t.txt")"
  local parts=$((2 * cutters + 2 * blades + 1))
  [ "$t" = single-cutter ] && parts=2
  echo "$t.$ext: $summary (expect $parts parts, diameter $d)"
  echo "$summary" | grep -q "parts=$parts open=0 " || fail "$t.$ext: $summary"
  [ "$(awk '$1 ~ /^[0-9]+$/ && $2 ~ /^[0-9]+$/' "$WORK/$t.txt" | wc -l)" -eq "$cutters" ] || fail "$t: cutter table has the wrong number of rows"
  [ -n "$d" ] || return 0  # no gauge: nothing to check the diameter against
  awk -v s="$summary" -v d="$d" 'BEGIN { split(s, a, "rmax="); r = a[2] + 0; if ((2 * r - d) > 0.01 || (d - 2 * r) > 0.01) exit 1 }' \
    || fail "$t.$ext: outer diameter $summary, expected $d"
}

for ext in stl ply obj; do
  check pdc-8.5in-6blade "$ext" 215.9
  check pdc-8.75in-7blade-deep-cone "$ext" 222.25
  check pdc-8.75in-7blade-shallow-cone "$ext" 222.25
done
check single-cutter stl ""
echo "1 passed, 0 failed"

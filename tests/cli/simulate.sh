# `bitsim simulate` on the voxel engine, small and coarse so it runs in seconds: the results
# folder is complete and consistent with the run, the headline numbers on stdout are the ones
# in summary.json, exports read back, and bad or interrupted runs leave no complete-looking
# result.
source "$(dirname "$0")/lib.bash"

coarse=(--set voxel.size=0.5mm)
helix=("$SOURCE_DIR/examples/single-cutter-helix.json" "${coarse[@]}" --set run.warmup_revolutions=0
       --set run.revolutions=0.1 --set run.step_deg=2)

# summary_number FILE KEY: a top-level number of summary.json (written with 2-space indents).
summary_number() { sed -n "s/^  \"$2\": \\([-0-9.eE+]*\\),\$/\\1/p" "$1"; }

check_folder() {  # folder [expected_steps]
  local dir="$1" expected="${2:-}"
  for f in summary.json steps.csv cutters.csv contacts.csv; do
    [ -s "$dir/$f" ] || fail "$dir/$f missing or empty"
  done
  [ ! -e "$dir/.partial" ] || fail "$dir/.partial left behind"
  local steps
  steps="$(summary_number "$dir/summary.json" steps)"
  [ -n "$steps" ] && [ "$steps" -gt 0 ] || fail "$dir: summary.json steps = '$steps'"
  [ -z "$expected" ] || [ "$steps" = "$expected" ] || fail "$dir: summary.json steps = '$steps', expected $expected"
  [ "$(wc -l < "$dir/steps.csv")" -eq $((steps + 1)) ] || fail "$dir/steps.csv: $(wc -l < "$dir/steps.csv") lines for $steps steps"
  grep -q '"engine": "voxel"' "$dir/summary.json" || fail "$dir/summary.json does not name the voxel engine"
}

# A single cutter on a helix, 0.1 revolution in 2-degree steps: 18 steps.
"$BITSIM" simulate "${helix[@]}" --out "$WORK/helix" --export-hole "$WORK/holes/hole.vtk" \
  --export-contacts "$WORK/contacts.ply" > "$WORK/helix.txt"
check_folder "$WORK/helix" 18
grep -q "^$WORK/helix: 18 steps" "$WORK/helix.txt" || fail "summary line: $(head -n 1 "$WORK/helix.txt")"
# The printed removed volume per revolution is summary.json's, to the 6 digits shown.
printed="$(sed -n 's/^  removed volume per rev *\([-0-9.eE+]*\) mm3$/\1/p' "$WORK/helix.txt")"
stored="$(summary_number "$WORK/helix/summary.json" removed_volume_per_rev_mm3)"
awk -v a="$printed" -v b="$stored" 'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b; exit !(a != "" && b > 0 && d <= 1e-5 * s) }' \
  || fail "printed volume per rev '$printed' vs summary.json '$stored'"
flags="$(grep -c '"reason":' "$WORK/helix/summary.json" || true)"
grep -Eq "^  flags +$flags\$" "$WORK/helix.txt" || fail "flag count: summary.json has $flags; $(grep flags "$WORK/helix.txt")"
# The hole reads back as one part named "hole" (its folder was created for it).
"$MESH_SUMMARY" "$WORK/holes/hole.vtk" > "$WORK/hole.txt" || fail "hole.vtk does not read back"
grep -q "^hole closed=" "$WORK/hole.txt" || fail "hole.vtk: $(cat "$WORK/hole.txt")"
grep -q "^parts=1 " "$WORK/hole.txt" || fail "hole.vtk: $(tail -n 1 "$WORK/hole.txt")"
# Contacts: either written (each a closed part) or reported as none.
if [ -e "$WORK/contacts.ply" ]; then
  "$MESH_SUMMARY" "$WORK/contacts.ply" | tail -n 1 | grep -q " open=0 " || fail "contacts.ply has open parts"
else
  grep -q "no contact part touched the rock" "$WORK/helix.txt" || fail "contacts.ply neither written nor reported"
fi

# The same case again into the same folder, quietly, with the level set: replaces the result.
"$BITSIM" simulate "${helix[@]}" --out "$WORK/helix" --export-hole "$WORK/hole.vdb" --quiet > "$WORK/quiet.txt"
[ ! -s "$WORK/quiet.txt" ] || fail "--quiet printed: $(cat "$WORK/quiet.txt")"
[ -s "$WORK/hole.vdb" ] || fail "hole.vdb missing or empty"
check_folder "$WORK/helix" 18

# A short linear scratch: every step measured.
"$BITSIM" simulate "$SOURCE_DIR/examples/linear-2mm.json" "${coarse[@]}" --set motion.length=10mm \
  --set run.step_mm=0.5 --out "$WORK/linear" > "$WORK/linear.txt"
check_folder "$WORK/linear"
[ "$(summary_number "$WORK/linear/summary.json" measured_steps)" = "$(summary_number "$WORK/linear/summary.json" steps)" ] \
  || fail "linear: not every step is measured"
grep -q "^  removed volume  " "$WORK/linear.txt" || fail "linear summary: $(cat "$WORK/linear.txt")"

# Bad export paths fail while parsing (exit 2), before anything runs or is written.
expect_exit 2 "unknown mesh format '.xyz'" -- "$BITSIM" simulate "${helix[@]}" --out "$WORK/never" --export-hole "$WORK/hole.xyz"
expect_exit 2 "unknown mesh format '.vdb'" -- "$BITSIM" simulate "${helix[@]}" --out "$WORK/never" --export-contacts "$WORK/c.vdb"
[ ! -e "$WORK/never" ] || fail "a refused run created its results folder"
touch "$WORK/file"
expect_exit 2 "exists and is not a folder" -- "$BITSIM" simulate "${helix[@]}" --out "$WORK/file"

# Ctrl-C: the run stops before its next step, exit 130 (the shell's code for SIGINT), one line
# saying where (--quiet: no progress lines, which a run whose stderr is no terminal prints every
# 5 %), and no summary.json. One SIGINT, as a terminal sends: without --foreground, timeout
# signals the command and then its whole process group, a second SIGINT that ends the program
# as a second Ctrl-C does when the first has been handled already (1 run in 4 here).
expect_exit 130 "cancelled at step [0-9]+ of [0-9]+ \(t = [^)]+ s\); nothing written" -- timeout --foreground -s INT --preserve-status 2 env --default-signal=INT \
  "$BITSIM" simulate "$SOURCE_DIR/examples/single-cutter-helix.json" "${coarse[@]}" --set run.revolutions=20 \
  --set run.step_deg=0.25 --quiet --out "$WORK/cancelled"
[ ! -e "$WORK/cancelled/summary.json" ] || fail "a cancelled run wrote summary.json"
echo "1 passed, 0 failed"

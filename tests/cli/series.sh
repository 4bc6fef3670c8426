# `simulate --export-series N`: every N-th step's hole, placed bit and touching contact parts as
# .vtp in <out>/series/, indexed by series.pvd; the last frame's hole is the run's final hole.
source "$(dirname "$0")/lib.bash"

# 60 steps of 6 deg: frames at steps 9, 19, ..., 59. Case #2's substrate rubs in every step, the
# warm-up's too when they are measured (voxel.warmup=measure).
"$BITSIM" simulate "$SOURCE_DIR/examples/case2-substrate-rubbing.json" --quiet --set voxel.size=1 --set run.step_deg=6 \
  --set run.warmup_revolutions=0.5 --set run.revolutions=0.5 --set voxel.warmup=measure --export-series 10 \
  --export-hole "$WORK/final.vtk" \
  --out "$WORK/run"
series="$WORK/run/series"
[ -s "$series/series.pvd" ] || fail "no series.pvd"
for kind in hole bit contacts; do
  [ "$(ls "$series" | grep -c "^${kind}_.*\.vtp$")" -eq 6 ] || fail "$kind frames: $(ls "$series" | tr '\n' ' ')"
done
[ "$(grep -c '<DataSet ' "$series/series.pvd")" -eq 18 ] || fail "series.pvd: $(cat "$series/series.pvd")"
grep -q 'timestep="0.5" part="0" name="hole" file="hole_000059.vtp"' "$series/series.pvd" \
  || fail "the last frame is not step 59 at 0.5 s: $(tail -n 5 "$series/series.pvd")"
# Each frame's bit is the whole bit: as many triangles as its exported meshes.
"$BITSIM" bit "$SOURCE_DIR/examples/case2-substrate-rubbing.json" --export "$WORK/bit.obj" > /dev/null
triangles="$(grep -c '^f ' "$WORK/bit.obj")"
polys() { sed -n 's/.*NumberOfPolys="\([0-9]*\)".*/\1/p' "$1"; }
for f in "$series"/bit_*.vtp; do [ "$(polys "$f")" = "$triangles" ] || fail "$f: $(polys "$f") triangles, the bit has $triangles"; done
# The last hole is the final hole.
final="$(sed -n 's/^POLYGONS \([0-9]*\) .*/\1/p' "$WORK/final.vtk")"
[ "$(polys "$series/hole_000059.vtp")" = "$final" ] || fail "last frame's hole $(polys "$series/hole_000059.vtp") triangles, final hole $final"
# The touching parts are in the contacts frames.
[ "$(sed -n 's/.*Name="part_names" NumberOfTuples="\([0-9]*\)".*/\1/p' "$series/contacts_000009.vtp")" -ge 1 ] \
  || fail "contacts frame names no part"
expect_exit 2 "--export-series: must be a whole number >= 1 \(got 0\)" -- "$BITSIM" simulate --export-series 0 --out "$WORK/zero"
echo "1 passed, 0 failed"

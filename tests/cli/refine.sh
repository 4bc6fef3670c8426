# `bitsim refine` on a shallow straight cut, which the voxel engine flags as a thin chip: the
# exact engine re-runs the flag's box and window, refined.json puts both volumes side by side,
# and the refined run's loads follow the exact records (one cutter: its forces scale with the
# volume it removes, so the WOB scales as the exact volume over the voxel one).
source "$(dirname "$0")/lib.bash"

case_args=("$SOURCE_DIR/examples/linear-2mm.json" --set voxel.size=0.25 --set motion.depth=0.3mm
           --set motion.length=4mm --set run.step_mm=0.5)
"$BITSIM" simulate "${case_args[@]}" --out "$WORK/thin" --quiet
grep -q '"reason": "thin_chip"' "$WORK/thin/summary.json" || fail "the shallow cut raised no thin-chip flag"
"$BITSIM" refine "$WORK/thin" --out "$WORK/refined" > "$WORK/refine.txt"
json="$WORK/refined/refined.json"
[ -s "$json" ] || fail "no refined.json"
[ -s "$WORK/refined/refined/summary.json" ] || fail "no refined results folder"
grep -q '"engine": "voxel+brep"' "$WORK/refined/refined/summary.json" || fail "refined folder not labelled voxel+brep"
grep -q '"matches": true' "$json" || fail "the voxel rerun differs from the stored result"

# The flag's volumes: both engines remove rock, within 15 % of each other at this depth (a
# 0.3 mm chip is just over a voxel thick: why it was flagged).
flag_value() {  # ENGINE KEY: of the first flag
  sed -n "/\"$1\": {/,/}/p" "$json" | head -n 6 | sed -n "s/^ *\"$2\": \\([-0-9.eE+]*\\),\\{0,1\\}\$/\\1/p" | head -n 1
}
voxel="$(flag_value voxel removed_volume_mm3)"
exact="$(flag_value exact removed_volume_mm3)"
grep -q '"real": true' "$json" || fail "the exact engine found no cut: $(cat "$json")"
awk -v v="$voxel" -v e="$exact" 'BEGIN { d = (v - e) / e; if (d < 0) d = -d; exit !(e > 0 && d < 0.15) }' ||
  fail "flag volumes: voxel $voxel, exact $exact"

# WOB before and after, as the summary line prints them, against the volume ratio.
line="$(grep "refined.json: " "$WORK/refine.txt")"
before="$(echo "$line" | sed -n 's/.*mean WOB \([-0-9.eE+]*\) -> .*/\1/p')"
after="$(echo "$line" | sed -n 's/.*mean WOB [-0-9.eE+]* -> \([-0-9.eE+]*\) N.*/\1/p')"
awk -v b="$before" -v a="$after" -v v="$voxel" -v e="$exact" \
  'BEGIN { r = (a / b) / (e / v); exit !(b > 0 && r > 0.97 && r < 1.03) }' ||
  fail "refined WOB $after vs voxel $before does not follow the volumes $exact / $voxel: $line"

# The flags answered together by one whole exact run, or by a region run each: the same answers.
"$BITSIM" refine "$WORK/thin" --out "$WORK/whole" --plan whole --quiet
"$BITSIM" refine "$WORK/thin" --out "$WORK/regions" --plan regions --quiet
/usr/bin/python3 - "$WORK/whole/refined.json" "$WORK/regions/refined.json" <<'PY' || fail "whole and region runs answer differently"
import json, sys
whole, regions = (json.load(open(p)) for p in sys.argv[1:])
assert whole["plan"]["kind"] == "whole" and len(whole["plan"]["runs"]) == 1, whole["plan"]
assert regions["plan"]["kind"] == "regions" and len(regions["plan"]["runs"]) == len(regions["flags"]) == 2, regions["plan"]
for a, b in zip(whole["flags"], regions["flags"]):
    assert a["real"] == b["real"], (a, b)
    for key, x in a["exact"].items():
        y = b["exact"][key]
        assert abs(x - y) <= 1e-9 * max(abs(x), abs(y), 1e-12), (a["part"], key, x, y)
assert whole["loads"]["refined"]["wob_N"]["mean"] - regions["loads"]["refined"]["wob_N"]["mean"] < 1e-9 * whole["loads"]["refined"]["wob_N"]["mean"]
PY
# --top 1: the flag that could move the loads most is refined, the other keeps its voxel values.
"$BITSIM" refine "$WORK/thin" --out "$WORK/top" --top 1 --quiet
/usr/bin/python3 - "$WORK/top/refined.json" <<'PY' || fail "--top 1 did not refine the flag of largest effect alone"
import json, sys
r = json.load(open(sys.argv[1]))
flags = r["flags"]
refined = [f for f in flags if f["exact"] is not None]
assert r["plan"]["refined_flags"] == 1 and len(refined) == 1, r["plan"]
assert refined[0]["effect"]["force_N"] == max(f["effect"]["force_N"] for f in flags), flags
assert all(f["real"] is None for f in flags if f["exact"] is None)
PY
"$BITSIM" report "$WORK/top" --no-figures --out "$WORK/report-top" > /dev/null
grep -q '"refined_flags": 1' "$WORK/report-top/report.json" || fail "the report of --top 1 does not count one refined flag"

# The report of a refine folder: its refined result, with each flag's verdict as refined.json has it.
"$BITSIM" report "$WORK/refined" --no-figures --out "$WORK/report" > /dev/null
/usr/bin/python3 - "$json" "$WORK/report/report.json" <<'PY' || fail "the report's refinement differs from refined.json"
import json, sys
refined, report = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
result = report["results"][0]
r = result["refinement"]
assert result["header"]["engine"] == "voxel+brep", result["header"]
assert r["flags"] == len(refined["flags"]) and r["real_flags"] == refined["real_flags"], r
assert sum(b["flags"] for b in r["by_reason"]) == r["flags"]
for row, flag in zip(r["rows"], refined["flags"]):
    assert row["real"] == flag["real"] and row["exact"] == flag["exact"] and row["voxel"] == flag["voxel"], (row, flag)
assert r["loads"]["refined"]["wob_N"] == refined["loads"]["refined"]["wob_N"]["mean"]
PY

# Refined in its own folder, then simulated there again: the report refuses the earlier refinement.
cp -r "$WORK/thin" "$WORK/again-here"
"$BITSIM" refine "$WORK/again-here" --quiet
"$BITSIM" simulate "${case_args[@]}" --set motion.depth=0.4mm --out "$WORK/again-here" --quiet
expect_exit 2 "refined.json: is the refinement of an earlier result than .*summary.json .*: refine it again" -- \
  "$BITSIM" report "$WORK/again-here" --no-figures --out "$WORK/report-again"

# A sweep folder: every set refined into its own folder, listed in the top refined.json.
"$BITSIM" sweep "${case_args[@]}" --grid motion.depth=0.3mm,0.4mm --out "$WORK/sweep" --quiet
"$BITSIM" refine "$WORK/sweep" --out "$WORK/sweep-refined" --quiet
for set in 001 002; do
  [ -s "$WORK/sweep-refined/sets/$set/refined.json" ] || fail "set $set not refined"
  [ -s "$WORK/sweep-refined/sets/$set/refined/summary.json" ] || fail "set $set has no refined results"
done
[ "$(grep -c '"set":' "$WORK/sweep-refined/refined.json")" -eq 2 ] || fail "top refined.json: $(cat "$WORK/sweep-refined/refined.json")"
expect_exit 2 "the refinement of a sweep: report its sets' folders" -- "$BITSIM" report "$WORK/sweep-refined" --out "$WORK/r-sweep"
# A set whose folder lost its summary: the other set is still refined, the lost one listed with
# why, and the command fails naming it.
cp -r "$WORK/sweep" "$WORK/sweep-lost"
rm "$WORK/sweep-lost/sets/001/summary.json"
expect_exit 1 "refine: 1 of 2 sets could not be refined \(the others are\): set 1: .*sets/001.*summary.json" -- \
  "$BITSIM" refine "$WORK/sweep-lost" --out "$WORK/lost-refined" --quiet
[ -s "$WORK/lost-refined/sets/002/refined.json" ] || fail "a set lacking its summary stopped the refinement of the others"
grep -q '"error":' "$WORK/lost-refined/refined.json" || fail "the lost set is not listed with its error"

# Only voxel results are refined; a folder that is no result is named.
expect_exit 2 "a voxel\+brep result; refine re-runs the flags of voxel results" -- \
  "$BITSIM" refine "$WORK/refined/refined" --out "$WORK/again"
mkdir "$WORK/empty"
expect_exit 2 "empty: not a results folder" -- "$BITSIM" refine "$WORK/empty"
echo "1 passed, 0 failed"

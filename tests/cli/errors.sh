# Bad input anywhere: exit 2 and one line naming the file, key or value; commands this build
# cannot run yet: exit 1 and one line saying so.
source "$(dirname "$0")/lib.bash"

printf '{ "motion": { "rmp": 150 } }\n' > "$WORK/typo.json"
expect_exit 2 "typo.json: motion.rmp: unknown key \(did you mean 'motion.rpm'\?\)" -- "$BITSIM" bit "$WORK/typo.json"
printf '{ "motion": { "rpm": -5 } }\n' > "$WORK/negative.json"
expect_exit 2 "negative.json: motion.rpm: must be \(0, 10000\] \(got -5\)" -- "$BITSIM" simulate "$WORK/negative.json"
printf '{ "motion": { "rpm": 120, }\n' > "$WORK/broken.json"
expect_exit 2 "broken.json:1:.*invalid JSON" -- "$BITSIM" config "$WORK/broken.json"
expect_exit 2 "nowhere.json: cannot open config file" -- "$BITSIM" bit "$WORK/nowhere.json"
expect_exit 2 "motion.rop \(from --set\): unknown unit 'furlong/h'" -- "$BITSIM" config --set "motion.rop=3 furlong/h"
expect_exit 2 "voxel.size \(from --set\): must be > 0" -- "$BITSIM" simulate --set voxel.size=0
expect_exit 2 "expected KEY=VALUE" -- "$BITSIM" bit --set motion.rpm
expect_exit 2 "bit.template \(from --set\): unknown value 'pdc-9in'" -- "$BITSIM" bit --set bit.template=pdc-9in
expect_exit 2 "no-such-command|subcommand" -- "$BITSIM" no-such-command
expect_exit 2 "unknown mesh format '.xyz'" -- "$BITSIM" bit --export "$WORK/bit.xyz"
[ ! -e "$WORK/bit.xyz" ] || fail "a failed export left a file behind"
expect_exit 2 "no such results folder" -- "$BITSIM" refine "$WORK/none"
expect_exit 2 "a .vdb level set needs --engine voxel" -- "$BITSIM" simulate --engine brep --export-hole "$WORK/hole.vdb"
[ ! -e "$WORK/hole.vdb" ] || fail "a refused export left a file behind"
expect_exit 2 "not a complete results folder \(no summary.json\)" -- "$BITSIM" report "$WORK" --out "$WORK/report"
# JSON by one set of rules: too deep, a key twice, a number beyond a double, a folder.
/usr/bin/python3 -c "print('{\"motion\":' + '[' * 150000 + ']' * 150000 + '}')" > "$WORK/deep.json"
expect_exit 2 "deep.json:1:[0-9]+: nested deeper than 64 levels" -- "$BITSIM" simulate "$WORK/deep.json"
printf '{ "motion": { "rpm": 100, "rpm": 120 } }\n' > "$WORK/twice.json"
expect_exit 2 "twice.json: key 'rpm' given twice in one object" -- "$BITSIM" config "$WORK/twice.json"
printf '{ "motion": { "rpm": 1e999 } }\n' > "$WORK/huge.json"
expect_exit 2 "huge.json: number overflow parsing '1e999'" -- "$BITSIM" config "$WORK/huge.json"
expect_exit 2 "--set motion.rpm: number overflow" -- "$BITSIM" config --set motion.rpm=1e999
expect_exit 2 "$WORK: is a folder, not a config file" -- "$BITSIM" simulate "$WORK"
# Runs that could not finish are refused before they start, naming what to change.
expect_exit 2 "3.6e\+14 steps \(run.warmup_revolutions \+ run.revolutions at run.step_deg\)" -- \
  "$BITSIM" simulate --set run.revolutions=1e12 --out "$WORK/never"
expect_exit 2 "voxel engine: its rock and parts would take about [0-9.e+]+ GB .*more than run.max_memory = 0.1 GB" -- \
  "$BITSIM" simulate --set "run.max_memory=100 MB" --out "$WORK/never"
expect_exit 2 "voxel engine: its rock and parts would take more memory than any machine has" -- \
  "$BITSIM" simulate --set voxel.size=1e-300 --out "$WORK/never"
expect_exit 2 "voxel.size = 20 mm is coarser than 1/16 of the smallest cutter \(16 mm, so at most 1 mm\)" -- \
  "$BITSIM" simulate --set voxel.size=20 --out "$WORK/never"
[ ! -e "$WORK/never" ] || fail "a refused run left a results folder"
# Messages that name what is wrong in words a user can act on.
expect_exit 2 "--jobs: must be a whole number >= 1 \(got 0\)" -- "$BITSIM" sweep --jobs 0 --grid motion.rpm=60,120 --out "$WORK/never"
head -c 300 /dev/urandom > "$WORK/random.csv"
printf '\n' >> "$WORK/random.csv"
expect_exit 2 "random.csv(: header column 1 '.*' is not a config key|: empty file|:[0-9]+: )" -- \
  "$BITSIM" sweep --cases "$WORK/random.csv" --out "$WORK/never"
printf 'motion.rmp\n60\n' > "$WORK/typo.csv"
expect_exit 2 "typo.csv: header column 1 'motion.rmp' is not a config key \(did you mean 'motion.rpm'\?\)" -- \
  "$BITSIM" sweep --cases "$WORK/typo.csv" --out "$WORK/never"
expect_exit 2 "motion.rpm \(from --set\): must be \(0, 10000\] \(got 1e\+300\)" -- "$BITSIM" simulate --set motion.rpm=1e300
expect_exit 2 "'rock.layers' has no entry 3 here \(give the whole list" -- "$BITSIM" config --set rock.layers.3.x=1
for command in simulate sweep refine compare bit config report; do
  "$BITSIM" "$command" --help > /dev/null || fail "$command --help"
done
# Every example config resolves.
for example in "$SOURCE_DIR"/examples/*.json; do
  "$BITSIM" config "$example" > /dev/null || fail "$example does not resolve"
done
echo "1 passed, 0 failed"

# Bad input anywhere: exit 2 and one line naming the file, key or value; commands this build
# cannot run yet: exit 1 and one line saying so.
source "$(dirname "$0")/lib.bash"

printf '{ "motion": { "rmp": 150 } }\n' > "$WORK/typo.json"
expect_exit 2 "typo.json: motion.rmp: unknown key \(did you mean 'motion.rpm'\?\)" -- "$BITSIM" bit "$WORK/typo.json"
printf '{ "motion": { "rpm": -5 } }\n' > "$WORK/negative.json"
expect_exit 2 "negative.json: motion.rpm: must be > 0 \(got -5\)" -- "$BITSIM" simulate "$WORK/negative.json"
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
for command in simulate sweep refine compare bit config report; do
  "$BITSIM" "$command" --help > /dev/null || fail "$command --help"
done
# Every example config resolves.
for example in "$SOURCE_DIR"/examples/*.json; do
  "$BITSIM" config "$example" > /dev/null || fail "$example does not resolve"
done
echo "1 passed, 0 failed"

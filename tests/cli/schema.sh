# `bitsim config --json-schema` against bitsim itself: every example validates, every config the
# schema rejects bitsim refuses too, and a default-valued config validates.
source "$(dirname "$0")/lib.bash"

python=/usr/bin/python3  # Debian's, which sees python3-jsonschema
if ! "$python" -c "import jsonschema" 2>/dev/null; then
  echo "schema.sh: skipped: python3-jsonschema is not installed" >&2
  exit 77
fi

"$BITSIM" config --json-schema > "$WORK/schema.json"
"$BITSIM" config > "$WORK/resolved.json"

# validate FILE...: each file's verdict, "valid" or "invalid: <first error>", one a line.
validate() {
  "$python" - "$WORK/schema.json" "$@" <<'PY'
import json, sys, jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft7Validator.check_schema(schema)
validator = jsonschema.Draft7Validator(schema)
for path in sys.argv[2:]:
    errors = sorted(validator.iter_errors(json.load(open(path))), key=lambda e: list(e.path))
    print(path + ": " + ("valid" if not errors else "invalid: " + errors[0].message))
PY
}

for example in "$SOURCE_DIR"/examples/*.json "$WORK/resolved.json"; do
  verdict="$(validate "$example")"
  [[ "$verdict" == *": valid" ]] || fail "$verdict"
done

# Configs the schema must reject, each refused by bitsim with exit 2 as well.
cat > "$WORK/unknown-key.json" <<'J'
{"motion": {"rmp": 120}}
J
cat > "$WORK/unknown-section.json" <<'J'
{"drill": {}}
J
cat > "$WORK/below-range.json" <<'J'
{"motion": {"rpm": -5}}
J
cat > "$WORK/above-range.json" <<'J'
{"motion": {"tilt": 12}}
J
cat > "$WORK/open-bound.json" <<'J'
{"motion": {"rpm": 0}}
J
cat > "$WORK/unknown-choice.json" <<'J'
{"motion": {"type": "spin"}}
J
cat > "$WORK/text-for-number.json" <<'J'
{"run": {"revolutions": true}}
J
cat > "$WORK/bad-list-entry.json" <<'J'
{"rock": {"layers": [{"dip": 95}]}}
J
cat > "$WORK/unknown-entry-key.json" <<'J'
{"rock": {"layers": [{"dipp": 5}]}}
J
cat > "$WORK/value-for-section.json" <<'J'
{"voxel": 0.5}
J
for bad in unknown-key unknown-section below-range above-range open-bound unknown-choice text-for-number \
           bad-list-entry unknown-entry-key value-for-section; do
  verdict="$(validate "$WORK/$bad.json")"
  [[ "$verdict" == *": invalid: "* ]] || fail "the schema accepts $bad.json"
  status=0
  "$BITSIM" config "$WORK/$bad.json" > /dev/null 2>&1 || status=$?
  [ "$status" -eq 2 ] || fail "bitsim exits $status on $bad.json, which the schema rejects"
done

# Quantities as strings with units and nulls (keys not given) validate, and bitsim takes them.
cat > "$WORK/units.json" <<'J'
{"bit": {"cutter": {"diameter": "0.625 in"}}, "motion": {"rop": "60 ft/h", "rpm": null}, "run": {"max_memory": "2 GB"}}
J
verdict="$(validate "$WORK/units.json")"
[[ "$verdict" == *": valid" ]] || fail "$verdict"
"$BITSIM" config "$WORK/units.json" > /dev/null
echo "schema: examples valid, 10 rejected configs refused by bitsim too"

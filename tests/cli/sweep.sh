# `bitsim sweep` on a small, coarse single-cutter case: every set of the grid runs with its own
# parameters, sweep.csv holds the numbers of each set's summary.json, a rerun resumes, shares
# merge into the unsharded sweep, and bad input is refused before anything runs.
source "$(dirname "$0")/lib.bash"

base=("$SOURCE_DIR/examples/single-cutter-helix.json" --set voxel.size=0.5mm --set run.warmup_revolutions=0
      --set run.revolutions=0.1 --set run.step_deg=2)
grid=(--grid motion.rpm=60,120 --grid motion.rop=10:20:2)

# column NAME FILE: the values of a sweep.csv column, one per line (no quoted fields here).
column() {
  awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next } { print $c }' "$2"
}

"$BITSIM" sweep "${base[@]}" "${grid[@]}" --jobs 2 --out "$WORK/sweep" > "$WORK/run.txt"
grep -q "4 sets, 4 run, 0 complete before, 0 failed, 0 not run" "$WORK/run.txt" || fail "$(cat "$WORK/run.txt")"
table="$WORK/sweep/sweep.csv"
[ "$(wc -l < "$table")" -eq 5 ] || fail "sweep.csv has $(wc -l < "$table") lines, expected 5"
[ "$(column status "$table" | sort -u)" = "ok" ] || fail "statuses: $(column status "$table" | tr '\n' ' ')"
[ "$(column set "$table" | tr '\n' ' ')" = "1 2 3 4 " ] || fail "set numbers: $(column set "$table" | tr '\n' ' ')"
# Each set ran its own parameters: the depth of cut per revolution is 1000 ROP / (60 rpm) mm.
paste -d, <(column motion.rpm "$table") <(column motion.rop "$table") <(column doc_per_rev_mm "$table") |
  awk -F, '{ e = 1000 * $2 / (60 * $1); d = $3 - e; if (d < 0) d = -d; if (d > 1e-9 * e) bad = bad " " NR }
           END { if (bad != "") { print "doc per rev wrong in rows" bad; exit 1 } }' || fail "doc_per_rev_mm"
# sweep.csv carries each set's summary numbers.
while IFS=, read -r folder volume; do
  stored="$(sed -n 's/^  "removed_volume_mm3": \([-0-9.eE+]*\),$/\1/p' "$WORK/sweep/$folder/summary.json")"
  [ "$stored" = "$volume" ] || fail "$folder: sweep.csv volume $volume, summary.json $stored"
done < <(paste -d, <(column folder "$table") <(column removed_volume_mm3 "$table"))

# The rubbing curve straight out of the sweep: case #2's edited cutter swept over its back rake
# (a key inside the bit.cutters list), its substrate's largest area in the sweep's substrate
# column as in the set's summary.json, rubbing at 0 deg and not at 10 deg.
"$BITSIM" sweep "$SOURCE_DIR/examples/case2-substrate-rubbing.json" --set voxel.size=1 --set run.step_deg=3 \
  --set run.revolutions=0.25 --grid bit.cutters.0.back_rake=0,10 --quiet --out "$WORK/rake"
rake="$WORK/rake/sweep.csv"
areas="$(column substrate_max_area_mm2 "$rake" | tr '\n' ' ')"
stored="$(grep -A3 '"part": "substrate_b1_02"' "$WORK/rake/sets/001/summary.json" | sed -n 's/^ *"max_area_mm2": \([-0-9.eE+]*\),$/\1/p' | head -n 1)"
[ "$(echo "$areas" | cut -d' ' -f1)" = "$stored" ] || fail "substrate areas $areas, set 1's summary $stored"
awk -v a="$areas" 'BEGIN { split(a, v, " "); exit !(v[1] > 5 && v[2] == 0) }' || fail "substrate areas over the back rake: $areas"
[ "$(column blade_max_area_mm2 "$rake" | sort -u)" = "0" ] || fail "blade areas: $(column blade_max_area_mm2 "$rake" | tr '\n' ' ')"
awk -v r="$(column rubbing_wob_pct "$rake" | head -n 1)" -v s="$(column substrate_wob_pct "$rake" | head -n 1)" \
  'BEGIN { d = r - s; if (d < 0) d = -d; exit !(r > 10 && d < 1e-6 * r) }' || fail "rubbing and substrate shares of WOB differ"

# The cores are those the process may run on (its affinity mask, as a Slurm job's), not the
# machine's: under taskset on one core, one set at a time.
if command -v taskset > /dev/null; then
  taskset -c 0 "$BITSIM" sweep "${base[@]}" --grid motion.rpm=60,90 --out "$WORK/one-core" > "$WORK/one-core.txt"
  grep -q "1 set at a time on 1 core" "$WORK/one-core.txt" || fail "under taskset -c 0: $(cat "$WORK/one-core.txt")"
fi
# Without a terminal, progress comes as plain lines every 5 %, the last at 100 %.
"$BITSIM" sweep "${base[@]}" --grid motion.rpm=60,90 --out "$WORK/logged" > /dev/null 2> "$WORK/logged.err"
tail -n 1 "$WORK/logged.err" | grep -q "^sweep: 100% (2/2 sets), .* elapsed, ETA " || fail "progress lines: $(cat "$WORK/logged.err")"
[ "$(grep -c '^sweep: ' "$WORK/logged.err")" -le 20 ] || fail "more than a line every 5 %: $(wc -l < "$WORK/logged.err")"

# A rerun finds every set complete and runs none; a set whose result is gone runs again.
"$BITSIM" sweep "${base[@]}" "${grid[@]}" --out "$WORK/sweep" --quiet
rm "$WORK/sweep/sets/003/summary.json"
"$BITSIM" sweep "${base[@]}" "${grid[@]}" --out "$WORK/sweep" > "$WORK/rerun.txt"
grep -q "4 sets, 1 run, 3 complete before" "$WORK/rerun.txt" || fail "rerun: $(cat "$WORK/rerun.txt")"
[ -s "$WORK/sweep/sets/003/summary.json" ] || fail "set 3 was not run again"
# Another sweep into the same folder is refused.
expect_exit 2 "sweep: holds another sweep \(grid differs" -- \
  "$BITSIM" sweep "${base[@]}" --grid motion.rpm=90 --out "$WORK/sweep"

# Two shares and their merge give the same sets and numbers as the whole sweep.
for share in 1 2; do
  "$BITSIM" sweep "${base[@]}" "${grid[@]}" --shard "$share/2" --jobs 1 --out "$WORK/share$share" --quiet
done
[ "$(column set "$WORK/share1/sweep.csv" | tr '\n' ' ')" = "1 3 " ] || fail "share 1/2 holds sets $(column set "$WORK/share1/sweep.csv")"
expect_exit 2 "--merge: 2 of the sweep's 4 sets are in none of the folders given \(set 2, of share 2/2" -- \
  "$BITSIM" sweep --merge "$WORK/share1" --out "$WORK/merged"
expect_exit 2 "share 1/2 is given twice" -- "$BITSIM" sweep --merge "$WORK/share1" "$WORK/share1" --out "$WORK/merged"
expect_exit 2 "is share 1/1 of the sweep, .*share1 one of 2" -- \
  "$BITSIM" sweep --merge "$WORK/share1" "$WORK/sweep" --out "$WORK/merged"
"$BITSIM" sweep --merge "$WORK/share2" "$WORK/share1" --out "$WORK/merged" > "$WORK/merge.txt"
grep -q "4 sets from 2 shares" "$WORK/merge.txt" || fail "merge: $(cat "$WORK/merge.txt")"
for name in set motion.rpm motion.rop status removed_volume_mm3 wob_N_mean; do
  [ "$(column "$name" "$WORK/merged/sweep.csv")" = "$(column "$name" "$table")" ] ||
    fail "merged column $name differs from the whole sweep's"
done
# The merged table names the set folders from where it is.
first="$(column folder "$WORK/merged/sweep.csv" | head -n 1)"
[ -s "$WORK/merged/$first/summary.json" ] || fail "merged folder column '$first' does not lead to a result"

# Sets from a cases file; an empty cell keeps the base value.
printf 'motion.rpm,motion.rop\n90,12\n150,\n' > "$WORK/cases.csv"
"$BITSIM" sweep "${base[@]}" --cases "$WORK/cases.csv" --out "$WORK/cases" --quiet
[ "$(column motion.rop "$WORK/cases/sweep.csv" | tr '\n' ' ')" = "12  " ] || fail "cases: $(cat "$WORK/cases/sweep.csv")"
expect_exit 2 "holds another sweep than" -- "$BITSIM" sweep --merge "$WORK/share1" "$WORK/cases" --out "$WORK/merged"

# Bad input: exit 2 before any set runs, naming the set and the key or value.
expect_exit 2 "set 1 \(motion.rmp=60\): .*motion.rmp .*unknown key \(did you mean 'motion.rpm'\?\)" -- \
  "$BITSIM" sweep "${base[@]}" --grid motion.rmp=60,120 --out "$WORK/bad"
expect_exit 2 "set 2 \(motion.rpm=-5\): .*motion.rpm.*must be \(0, 10000\]" -- \
  "$BITSIM" sweep "${base[@]}" --grid motion.rpm=60,-5 --out "$WORK/bad"
[ ! -e "$WORK/bad" ] || fail "a refused sweep left a folder"
expect_exit 2 "--grid motion.rpm=60:120: expected three fields" -- "$BITSIM" sweep "${base[@]}" --grid motion.rpm=60:120
expect_exit 2 "--shard 3/2: I is out of range" -- "$BITSIM" sweep "${base[@]}" "${grid[@]}" --shard 3/2
expect_exit 2 "--shard auto: SLURM_ARRAY_TASK_ID is not set \(not a task of a Slurm job array\); give --shard I/N" -- \
  env -u SLURM_ARRAY_TASK_ID "$BITSIM" sweep "${base[@]}" "${grid[@]}" --shard auto
# In an array's task: its share, named as --shard I/N names it.
SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_STEP=1 \
  "$BITSIM" sweep "${base[@]}" "${grid[@]}" --shard auto --quiet --out "$WORK/auto-share"
grep -q '"shard": "2/2"' "$WORK/auto-share/sweep.json" || fail "--shard auto in task 2 of 2: $(cat "$WORK/auto-share/sweep.json")"
expect_exit 2 "give the sets with --grid" -- "$BITSIM" sweep "${base[@]}"
expect_exit 2 "sweep --merge: give the merged sweep's folder with --out" -- "$BITSIM" sweep --merge "$WORK/share1"
echo "1 passed, 0 failed"

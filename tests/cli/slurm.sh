# The Slurm job-array recipe of docs/screening.md on a real Slurm: a one-node cluster on loopback
# (munged, slurmctld and slurmd started here with a generated key and slurm.conf, stopped at the
# end), the recipe submitted with `sbatch --wait` on a small grid in three shares (`--shard
# auto`), the shares merged, and the merged sweep.csv equal to an unsharded sweep's but for the
# wall times and the folders. Skipped (exit 77), not passed, where Slurm cannot start.
source "$(dirname "$0")/lib.bash"

skip() { echo "SKIPPED: $*"; exit 77; }
for tool in munged munge slurmctld slurmd sbatch sinfo; do
  command -v "$tool" > /dev/null || skip "$tool is not installed (scripts/setup.sh installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs"

# The recipe, as the documentation gives it.
recipe="$WORK/recipe.sbatch"
sed -n '/As a Slurm job array/,/^```$/p' "$SOURCE_DIR/docs/screening.md" | sed -n '/^```bash$/,/^```$/p' | sed '1d;$d' \
  > "$recipe"
grep -q -- '--shard auto' "$recipe" || fail "no recipe with --shard auto in docs/screening.md: $(cat "$recipe")"
# Its case and grid made small, its bitsim this build's: everything else as written.
case_args="$SOURCE_DIR/examples/single-cutter-helix.json --set voxel.size=1 --set run.step_deg=6"
case_args+=" --set run.warmup_revolutions=0 --set run.revolutions=0.25"
grid=(--grid motion.rpm=60,120,180 --grid motion.rop=10,20)
sed -i -e "s|^bitsim sweep case.json|\"$BITSIM\" sweep $case_args|" \
  -e "s|--grid motion.rpm=[^ ]* --grid motion.rop=[^ ]*|${grid[*]}|" "$recipe"
grep -q "$BITSIM\" sweep" "$recipe" || fail "the recipe's command was not found: $(cat "$recipe")"

# A one-node Slurm on loopback, everything under $WORK (munged wants its socket's folder open to
# all for execute).
chmod 755 "$WORK"
state="$WORK/slurm"
mkdir -p "$state/munge" "$state/ctld" "$state/spool"
chmod 755 "$state" "$state/munge"
dd if=/dev/urandom of="$state/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$state/munge/munge.key"
socket="$state/munge/munge.socket"
stop() {
  for pid_file in "$state/slurmd.pid" "$state/slurmctld.pid" "$state/munge/munged.pid"; do
    [ -s "$pid_file" ] && kill "$(cat "$pid_file")" 2> /dev/null || true
  done
  sleep 1
  rm -rf "$WORK"
}
trap stop EXIT
munged --force --key-file="$state/munge/munge.key" --socket="$socket" --pid-file="$state/munge/munged.pid" \
  --log-file="$state/munge/munged.log" --seed-file="$state/munge/munged.seed" ||
  skip "munged did not start: $(tail -n 2 "$state/munge/munged.log" 2> /dev/null)"
munge -S "$socket" -n > /dev/null || skip "munge cannot reach munged"

# Ports the machine is not using (an earlier run's daemons, or a real Slurm).
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
ctld_port=16917
while ! port_free "$ctld_port" || ! port_free $((ctld_port + 1)); do ctld_port=$((ctld_port + 2)); done
node="$(hostname -s)"
cpus="$(nproc)"
export SLURM_CONF="$state/slurm.conf"
cat > "$SLURM_CONF" <<EOF
ClusterName=bitsimtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(tail -n 2 "$state/slurmctld.log" 2> /dev/null)"
slurmd -f "$SLURM_CONF" || skip "slurmd did not start: $(tail -n 2 "$state/slurmd.log" 2> /dev/null)"
for _ in $(seq 60); do
  sinfo -h -o %t 2> /dev/null | grep -q idle && break
  sleep 0.5
done
sinfo -h -o %t | grep -q idle || skip "the node did not come up: $(sinfo 2>&1 | tail -n 2)"

# The recipe as an array of three shares, one core each (sbatch's options beat the script's).
cd "$WORK"
timeout 600 sbatch --wait --array=1-3 --cpus-per-task=1 --output="$WORK/task-%a.log" "$recipe" > "$WORK/sbatch.txt" ||
  fail "the array failed: $(cat "$WORK/sbatch.txt" "$WORK"/task-*.log 2> /dev/null | tail -n 20)"
for share in 1 2 3; do
  [ -s "$WORK/sweep/share-$share/sweep.csv" ] || fail "share $share wrote no sweep.csv: $(cat "$WORK/task-$share.log")"
  grep -q '"shard": "'"$share"'/3"' "$WORK/sweep/share-$share/sweep.json" || fail "task $share did not take share $share/3"
done
"$BITSIM" sweep --merge "$WORK"/sweep/share-* --out "$WORK/sweep/all" --quiet
# shellcheck disable=SC2086  # case_args is words
"$BITSIM" sweep $case_args "${grid[@]}" --out "$WORK/whole" --quiet
/usr/bin/python3 - "$WORK/sweep/all/sweep.csv" "$WORK/whole/sweep.csv" <<'PY' || fail "the merged sweep differs from the whole one"
import csv, sys
def rows(path):
    with open(path, newline="") as f:
        table = list(csv.DictReader(f))
    return [{k: v for k, v in row.items() if k not in ("wall_time_s", "folder")} for row in table]
merged, whole = rows(sys.argv[1]), rows(sys.argv[2])
assert len(whole) == 6 and len(merged) == 6, (len(merged), len(whole))
assert all(row["status"] == "ok" for row in whole), whole
for a, b in zip(merged, whole):
    assert a == b, (a, b)
PY
echo "1 passed, 0 failed (a sweep of 6 sets in 3 shares on a one-node Slurm)"

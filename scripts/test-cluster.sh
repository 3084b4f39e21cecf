#!/usr/bin/env bash
# make test-cluster: a real one-node Slurm on localhost (munge, slurmctld, slurmd from Debian's
# packages; proctrack/linuxproc, task/none; run as root), a small sweep plan submitted with
# sbatch and waited for, collected, and compared with the same sweep run in process. Every
# daemon this script starts is stopped on exit, whatever happens.
# Usage: scripts/test-cluster.sh BUILD_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:?usage: test-cluster.sh BUILD_DIR}")
hydroleg="$build/hydroleg"
[ -x "$hydroleg" ] || { echo "test-cluster: no $hydroleg (make build first)" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "test-cluster: the one-node Slurm runs as root here; run as root" >&2; exit 2; }

work=$(mktemp -d /tmp/hydroleg_cluster.XXXXXX)
conf="$work/etc/slurm.conf"
host=$(hostname -s)
mkdir -p "$work/etc" "$work/state" "$work/spool" "$work/log" "$work/run"
pids=()
cleanup() {
  set +e
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done; kill -9 "$p" 2>/dev/null; done
  if [ "${KEEP:-0}" != 1 ]; then rm -rf "$work"; fi
}
trap cleanup EXIT

# munge: a key of our own and a daemon on our own socket
dd if=/dev/urandom of="$work/etc/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/etc/munge.key"
socket="$work/run/munge.socket"
munged --force --key-file="$work/etc/munge.key" --socket="$socket" \
  --pid-file="$work/run/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/run/munge.seed"
for _ in $(seq 50); do [ -s "$work/run/munged.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/run/munged.pid")")

cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
cat > "$conf" <<CONF
ClusterName=hydroleg-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
slurmctld -f "$conf"
for _ in $(seq 50); do [ -s "$work/run/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/run/slurmctld.pid")")
slurmd -f "$conf"
for _ in $(seq 50); do [ -s "$work/run/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$work/run/slurmd.pid")")
for _ in $(seq 100); do sinfo -h -o %t 2>/dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %t | grep -q idle || { echo "test-cluster: the node never came up"; tail -20 "$work"/log/*.log; exit 1; }
echo "test-cluster: one-node Slurm up ($host, $cpus CPUs)"

# the same small sweep planned for Slurm and run in process
args=(scenarios/up_down.yaml scenarios/side_to_side_fixed.yaml --set motion.frequency_hz=0.4,0.6 --duration 2.5)
"$hydroleg" sweep "${args[@]}" --plan "$work/plan"
start=$(date +%s.%N)
sbatch --wait --quiet "$work/plan/slurm.sbatch"
end=$(date +%s.%N)
"$hydroleg" sweep --collect "$work/plan"
"$hydroleg" sweep "${args[@]}" --threads 2 --out "$work/inproc" > /dev/null
# every cell equal but for its wall-clock speed
python3 - "$work/plan/sweep.json" "$work/inproc/sweep.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for j in (a, b):
    for c in j["cells"]:
        c.pop("real_time_factor")
if a != b:
    print("test-cluster: the collected sweep differs from the in-process one", file=sys.stderr)
    sys.exit(1)
print(f"test-cluster: {len(a['cells'])} cells collected from Slurm equal the in-process sweep")
PY
cells=$(wc -l < "$work/plan/jobs.txt")
awk -v s="$start" -v e="$end" -v n="$cells" 'BEGIN { printf "test-cluster: sbatch --wait of %d cells took %.1f s\n", n, e - s }' 

#!/usr/bin/env bash
# Scale-out of `hector sweep` on existing engines (issue #18 item 2, docs/sweeps.md), as the
# ctest test sweep_cluster (label cluster):
#   1. the small sweep below unsharded (--jobs 2): the reference summary.json;
#   2. GNU parallel runs its 4 shards (--shard I/4), `hector sweep merge` combines them: the
#      merged summary.json must equal the reference byte for byte;
#   3. a one-node Slurm on localhost (Debian slurm-wlm + munge, started here as root in a
#      temporary folder: munged, slurmctld, slurmd) runs the shards as a job array
#      (sbatch --array=0-3 --wait tools/slurm/sweep.sbatch), merged and compared the same way.
# Every daemon it starts is stopped on exit, also on failure (trap). Usage:
#   cluster_sweep_test.sh HECTOR SOURCE_DIR
set -euo pipefail
hector="$(realpath "$1")"
src="$(realpath "$2")"
work="$(mktemp -d /tmp/hector_cluster_test.XXXXXX)"
daemons=()

log() { echo "[cluster] $*"; }
fail() {
  echo "FAIL: $*"
  exit 1
}
cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    scancel --quiet --user="$(id -un)" 2>/dev/null || true
  fi
  # daemons in reverse start order, by the pids this script started
  local i
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
    kill "${daemons[i]}" 2>/dev/null || true
  done
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
    for _ in $(seq 50); do kill -0 "${daemons[i]}" 2>/dev/null || break; sleep 0.1; done
    kill -9 "${daemons[i]}" 2>/dev/null || true
  done
  if [ "$rc" -ne 0 ]; then
    for f in "$work"/*.log "$work"/out/*.out; do
      [ -f "$f" ] && { echo "---- $f"; tail -n 30 "$f"; }
    done
  fi
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT

for tool in parallel munged slurmctld slurmd sbatch scancel sinfo; do
  command -v "$tool" >/dev/null || fail "$tool not found (setup.sh installs parallel, munge, slurm-wlm)"
done

# a small sweep: 8 short standing trials of push.yaml, pushes before 0.3 s
cat > "$work/sweep.yaml" <<YAML
name: cluster_test
base: $src/scenarios/push.yaml
trials: 8
seed: 7
timeout_s: 120
set: [duration_s=0.4, pass.max_recovery_error=null, pass.recovery_time=null]
push:
  direction_deg: {uniform: [0, 360]}
  impulse: {choice: [1, 2]}
  start: {uniform: [0.1, 0.2]}
draws:
  - {key: sim.seed, integer: [1, 1000]}
bins:
  - {value: push.direction_deg, edges: [0, 180, 360]}
  - {value: push.impulse}
YAML
mkdir -p "$work/out"

log "reference: unsharded"
"$hector" sweep "$work/sweep.yaml" --out "$work/out/all" --jobs 2 --quiet

log "GNU parallel: 4 shards"
parallel --will-cite --halt now,fail=1 -j 2 \
  "$hector" sweep "$work/sweep.yaml" --out "$work/out/parallel/shard_{}" --shard {}/4 --jobs 1 \
  --quiet ::: 0 1 2 3 >"$work/parallel.log"
"$hector" sweep merge "$work"/out/parallel/shard_* --out "$work/out/parallel/merged" --quiet \
  >"$work/merge_parallel.log"
cmp "$work/out/all/summary.json" "$work/out/parallel/merged/summary.json" ||
  fail "GNU parallel: merged summary differs from the unsharded one"
log "GNU parallel: merged summary equals the unsharded one"

# one-node Slurm on localhost
host="$(hostname -s)"
cpus="$(nproc)"
mkdir -p "$work/munge" "$work/slurm/state" "$work/slurm/spool"
chmod 711 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 400 "$work/munge/munge.key"
log "starting munged"
munged --force --foreground --socket="$work/munge/munge.socket" \
  --key-file="$work/munge/munge.key" --pid-file="$work/munge/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munge/munged.seed" >"$work/munged.out" 2>&1 &
daemons+=($!)
for _ in $(seq 50); do [ -S "$work/munge/munge.socket" ] && break; sleep 0.1; done
[ -S "$work/munge/munge.socket" ] || fail "munged did not start"

# free ports for this run (another Slurm on the machine keeps its own)
port=$((20000 + RANDOM % 20000))
export SLURM_CONF="$work/slurm/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=hectortest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/slurm/state
SlurmdSpoolDir=$work/slurm/spool
SlurmctldPidFile=$work/slurm/slurmctld.pid
SlurmdPidFile=$work/slurm/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=10
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=hector Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
log "starting slurmctld and slurmd (port $port)"
slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
daemons+=($!)
ready=0
for _ in $(seq 100); do
  if sinfo -h -o "%t" 2>/dev/null | grep -qE "^(idle|mix|alloc)"; then ready=1; break; fi
  sleep 0.2
done
[ "$ready" = 1 ] || fail "the Slurm node did not come up: $(sinfo 2>&1 | tail -n 3)"
log "Slurm node up: $(sinfo -h -o '%P %D %t %c')"

log "sbatch --array=0-3 --wait"
(
  cd "$work/out"
  HECTOR="$hector" SWEEP="$work/sweep.yaml" OUT="$work/out/slurm" \
    sbatch --array=0-3 --wait --quiet "$src/tools/slurm/sweep.sbatch"
) || fail "the Slurm job array failed"
"$hector" sweep merge "$work"/out/slurm/shard_* --out "$work/out/slurm/merged" --quiet \
  >"$work/merge_slurm.log"
cmp "$work/out/all/summary.json" "$work/out/slurm/merged/summary.json" ||
  fail "Slurm: merged summary differs from the unsharded one"
log "Slurm: merged summary equals the unsharded one"
echo "PASS"

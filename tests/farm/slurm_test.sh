#!/usr/bin/env bash
# CTest (label farm): starts a single-node Slurm on 127.0.0.1 (munge, slurmctld, slurmd), renders
# a scene as a 4-task job array plus a dependent merge, and checks the merged image is bit for bit
# the single-process render. Exits 77 (skipped) when Slurm is missing or its daemons cannot start.
#   slurm_test.sh LANCER SOURCE_DIR
set -uo pipefail
lancer=$(realpath "$1")
src=$(realpath "$2")
skip() { echo "SKIPPED: $*"; exit 77; }
for cmd in slurmctld slurmd sbatch munged; do command -v "$cmd" >/dev/null || skip "$cmd not installed (Debian slurm-wlm, munge)"; done
[ "$(id -u)" = 0 ] || skip "needs root to start munged and slurmd"

work=$(mktemp -d /tmp/lancer-slurm.XXXXXX)
mkdir -p "$work/state" "$work/spool/localhost" "$work/log" "$work/out"
pids=()
cleanup() {
  [ ${#pids[@]} -gt 0 ] && kill "${pids[@]}" 2>/dev/null
  [ -f /run/munge/munged.pid ] && [ -n "${started_munge:-}" ] && kill "$(cat /run/munge/munged.pid)" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# munge
[ -s /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key >/dev/null 2>&1 || skip "cannot create a munge key"
chown munge:munge /etc/munge/munge.key && chmod 0400 /etc/munge/munge.key
install -d -o munge -g munge -m 0755 /run/munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  runuser -u munge -- /usr/sbin/munged || skip "munged does not start"
  started_munge=1
  sleep 0.2
fi
munge -n | unmunge >/dev/null 2>&1 || skip "munge does not authenticate"

cpus=$(nproc)
cat > "$work/slurm.conf" <<CONF
ClusterName=lancerci
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool/%n
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerParameters=batch_sched_delay=0
DependencyParameters=kill_invalid_depend
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus Boards=1 SocketsPerBoard=1 CoresPerSocket=$cpus ThreadsPerCore=1 RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
cd "$work"
slurmctld -D -i > log/slurmctld.out 2>&1 & pids+=($!)
slurmd -D -N localhost > log/slurmd.out 2>&1 & pids+=($!)
for _ in $(seq 1 80); do
  [ "$(sinfo -h -N -o %T 2>/dev/null)" = idle ] && break
  sleep 0.25
done
[ "$(sinfo -h -N -o %T 2>/dev/null)" = idle ] || { tail -5 log/*.log; skip "the Slurm node did not become idle"; }

scene=$src/scenes/penumbra.json
args="--width 160 --height 120 --spp 8"
t0=$(date +%s.%N)
# shellcheck disable=SC2086
"$lancer" render "$scene" $args --progress none -o "$work/full.exr" >/dev/null || { echo "FAIL: full render"; exit 1; }
t1=$(date +%s.%N)
OUTDIR=$work/out/tiles WAIT=1 "$src/scripts/slurm/submit" "$scene" 4 "$work/out/merged.exr" $args || {
  echo "FAIL: the Slurm jobs did not complete"; cat "$work"/out/tiles/*.out 2>/dev/null; exit 1; }
t2=$(date +%s.%N)
[ -f "$work/out/merged.exr" ] || { echo "FAIL: no merged image"; exit 1; }
"$lancer" compare "$work/out/merged.exr" "$work/full.exr" --max-error 0 >/dev/null || {
  echo "FAIL: the merged image differs from the single-process render"; exit 1; }
awk -v a="$t0" -v b="$t1" -v c="$t2" 'BEGIN { printf "PASS: 4-tile Slurm array + merge in %.1f s (single process %.2f s); merged image bit-identical\n", c - b, b - a }'

#!/usr/bin/env bash
# A private single-node SLURM cluster on this machine, for testing the workflow's SLURM path:
# munged, slurmctld and slurmd with their configuration, state, sockets and logs in DIR, on ports
# of their own (PORT and PORT + 1), so that nothing of the machine's own set-up is used or
# changed. Needs root (slurmd starts jobs as their user) and Debian's slurm-wlm and munge.
#   scripts/slurm_local.sh start DIR [PORT]    then: export SLURM_CONF=DIR/slurm.conf
#   scripts/slurm_local.sh stop DIR
set -euo pipefail
cmd=${1:?usage: slurm_local.sh start|stop DIR [PORT]} dir=${2:?usage: slurm_local.sh start|stop DIR [PORT]}
port=${3:-16817}
if [ "$cmd" = stop ]; then
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] && kill "$(cat "$dir/$d.pid")" 2>/dev/null || true
  done
  exit 0
fi
[ "$cmd" = start ] || { echo "slurm_local.sh: unknown command '$cmd' (start or stop)" >&2; exit 2; }
for p in "$port" $((port + 1)); do  # a listener there answers a connection
  if (: > "/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
    echo "slurm_local: port $p is in use; start with another PORT" >&2
    exit 1
  fi
done
mkdir -p "$dir/state" "$dir/spool"
dir=$(cd "$dir" && pwd)
host=$(hostname -s)
cpus=$(nproc)
mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
cat > "$dir/slurm.conf" <<CONF
ClusterName=bedshear-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge=3600
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
# munge's key: the machine's when there is one, else one of this cluster's own.
key=/etc/munge/munge.key
if [ ! -r "$key" ]; then
  key=$dir/munge.key
  [ -f "$key" ] || { dd if=/dev/urandom of="$key" bs=1024 count=1 2>/dev/null; chmod 400 "$key"; }
fi
/usr/sbin/munged --socket="$dir/munge.socket" --pid-file="$dir/munged.pid" \
  --log-file="$dir/munged.log" --seed-file="$dir/munge.seed" --key-file="$key" -f
export SLURM_CONF=$dir/slurm.conf
/usr/sbin/slurmctld -f "$SLURM_CONF"
/usr/sbin/slurmd -f "$SLURM_CONF"
# Up to 30 s of wall time: sinfo waits for an unreachable controller, so each try is bounded,
# and a controller that has exited (a port taken meanwhile) ends the wait at once.
deadline=$((SECONDS + 30))
while [ "$SECONDS" -lt "$deadline" ]; do
  timeout 5 sinfo -h -o %t 2>/dev/null | grep -q idle && {
    echo "slurm_local: up, SLURM_CONF=$SLURM_CONF"
    exit 0
  }
  if ! kill -0 "$(cat "$dir/slurmctld.pid" 2>/dev/null || echo 0)" 2>/dev/null; then
    echo "slurm_local: slurmctld exited: $(grep -m1 fatal "$dir/slurmctld.log" || true)" >&2
    exit 1
  fi
  sleep 0.5
done
echo "slurm_local: the node did not come up within 30 s; see $dir/slurmctld.log and slurmd.log" >&2
exit 1

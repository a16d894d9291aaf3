#!/usr/bin/env bash
# A one-node Slurm cluster on this machine for the slurm tests (Debian's slurm-wlm and munge):
#   slurm_cluster.sh start DIR   generated munge key, a minimal slurm.conf with this node's real
#                                CPUs and memory (slurmd -C), free ports, no cgroup plugins;
#                                munged, slurmctld and slurmd started in the foreground as
#                                background processes; waits until the node is idle
#   slurm_cluster.sh stop DIR    stops the three daemons it started (by their process ids) and
#                                removes DIR
# Clients use it with SLURM_CONF=DIR/slurm.conf (DIR/env sets it). Exit status 77 (skipped):
# Slurm or munge not installed, or not root (slurmd runs jobs as their users); with
# DOCKSIM_REQUIRE_CLUSTER_TESTS=1 those fail instead.
set -u
cmd=${1:?start or stop}
dir=${2:?state directory}

skip() {
  echo "skipped: $1"
  [ -n "${DOCKSIM_REQUIRE_CLUSTER_TESTS:-}" ] && exit 1
  exit 77
}

stop() {
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] || continue
    pid=$(cat "$dir/$d.pid")
    if kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid"
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
    fi
    rm -f "$dir/$d.pid"
  done
}

if [ "$cmd" = stop ]; then
  [ -d "$dir" ] || exit 0
  # Jobs still running (a failed test) end with the cluster.
  if [ -f "$dir/slurm.conf" ] && command -v scancel > /dev/null; then
    SLURM_CONF="$dir/slurm.conf" timeout 10 scancel --user="$(id -un)" 2>/dev/null
  fi
  stop
  echo "slurm cluster stopped"
  rm -rf "$dir"
  exit 0
fi
[ "$cmd" = start ] || { echo "usage: slurm_cluster.sh start|stop DIR" >&2; exit 2; }

for p in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$p" > /dev/null || skip "$p not found (Debian: apt-get install slurm-wlm munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs (run the slurm tests as root)"

rm -rf "$dir"
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log"
chmod 755 "$dir/munge"
trap 'echo "slurm cluster failed to start; logs:"; tail -n 20 "$dir"/log/* 2>/dev/null; stop; exit 1' ERR
set -e

# ---- munge: a fresh key, its own socket ------------------------------------------------------
head -c 1024 /dev/urandom > "$dir/munge/munge.key"
chmod 400 "$dir/munge/munge.key"
munged -F --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
  --pid-file="$dir/munge/pid" --seed-file="$dir/munge/seed" --log-file="$dir/log/munged.log" \
  < /dev/null > "$dir/log/munged.out" 2>&1 &
echo $! > "$dir/munged.pid"
for _ in $(seq 100); do [ -S "$dir/munge/socket" ] && break; sleep 0.1; done
munge -S "$dir/munge/socket" -n | unmunge -S "$dir/munge/socket" > /dev/null

# ---- slurm.conf: this node as it is, two free ports -----------------------------------------
node=$(hostname -s)
hw=$(slurmd -C | head -n 1)
cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<< "$hw")
mem=$(sed -n 's/.*RealMemory=\([0-9]*\).*/\1/p' <<< "$hw")
read -r port1 port2 < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
cat > "$dir/slurm.conf" <<EOF
# A one-node test cluster (tests/sweep/slurm_cluster.sh): no cgroups, no accounting.
ClusterName=docksimtest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port1
SlurmdPort=$port2
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pidfile
SlurmdPidFile=$dir/slurmd.pidfile
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
KillWait=10
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
echo "export SLURM_CONF=$dir/slurm.conf" > "$dir/env"
export SLURM_CONF="$dir/slurm.conf"

# ---- the daemons, in the foreground of background processes ---------------------------------
slurmctld -D -i -f "$SLURM_CONF" < /dev/null > "$dir/log/slurmctld.out" 2>&1 &
echo $! > "$dir/slurmctld.pid"
slurmd -D -f "$SLURM_CONF" -N "$node" < /dev/null > "$dir/log/slurmd.out" 2>&1 &
echo $! > "$dir/slurmd.pid"

# ---- ready: the controller answers and the node is idle ---------------------------------------
for _ in $(seq 300); do
  state=$(sinfo -h -n "$node" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
trap - ERR
if [ "$state" != idle ]; then
  echo "slurm cluster not ready after 60 s (node state '$state'); logs:"
  tail -n 20 "$dir"/log/*
  stop
  exit 1
fi
echo "slurm cluster ready: node $node ($cpus CPUs, $mem MB), slurmctld port $port1, slurmd port $port2, SLURM_CONF=$SLURM_CONF"

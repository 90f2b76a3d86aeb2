#!/usr/bin/env bash
# A throw-away Slurm cluster on this machine, for testing the batch scripts for real.
#
#   local-cluster.sh start DIR [NODES] [CPUS_PER_NODE]   start munged, slurmctld and NODES slurmd
#   local-cluster.sh stop DIR                              stop every daemon it started (by PID)
#   local-cluster.sh env DIR                               print the environment for sbatch & co
#
# Everything (keys, config, spool, logs, PID files) lives under DIR; nothing is installed or
# enabled system-wide. Nodes are virtual: several slurmd on this host (slurmd -N lnodeK), each
# with its own port, all at 127.0.0.1. Needs root and Debian's slurm-wlm and munge. No systemd,
# no cgroups (proctrack/linuxproc, task/none), no accounting.
set -euo pipefail

cmd=${1:?usage: local-cluster.sh start|stop|env DIR [NODES] [CPUS]}
dir=${2:?usage: local-cluster.sh start|stop|env DIR [NODES] [CPUS]}
nodes=${3:-2}
cpus=${4:-4}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
# Ports derived from the folder so that two clusters on one machine do not collide, below the
# kernel's ephemeral range (32768-60999): a port there can be held by another program's client
# connection (a connection storm left slurmctld unable to bind, and it died before logging).
base=$(( 20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 12000 ))

print_env() {
  echo "export SLURM_CONF=$dir/slurm.conf"
}

start() {
  mkdir -p "$dir/munge" "$dir/ctld" "$dir/log" "$dir/spool"
  # munge: a fresh key, a private socket, run as the munge user (munged refuses root).
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chown -R munge:munge "$dir/munge"
  chmod 711 "$dir/munge"
  chmod 400 "$dir/munge/munge.key"
  su -s /bin/sh munge -c "munged --key-file=$dir/munge/munge.key --socket=$dir/munge/munge.socket \
      --pid-file=$dir/munge/munged.pid --log-file=$dir/munge/munged.log --seed-file=$dir/munge/munged.seed"

  local host
  host=$(hostname -s)
  {
    echo "ClusterName=shepherdtest"
    echo "SlurmctldHost=$host(127.0.0.1)"
    echo "SlurmctldPort=$base"
    echo "AuthType=auth/munge"
    # cred_expire: a requeued job waits this long (+1 s) before it may start again (default 120).
    echo "AuthInfo=socket=$dir/munge/munge.socket,cred_expire=10"
    echo "CredType=cred/munge"
    echo "SlurmUser=root"
    echo "SlurmdUser=root"
    echo "StateSaveLocation=$dir/ctld"
    echo "SlurmdSpoolDir=$dir/spool/%n"
    echo "SlurmctldPidFile=$dir/slurmctld.pid"
    echo "SlurmdPidFile=$dir/slurmd.%n.pid"
    echo "SlurmctldLogFile=$dir/log/slurmctld.log"
    echo "SlurmdLogFile=$dir/log/slurmd.%n.log"
    echo "ProctrackType=proctrack/linuxproc"
    echo "TaskPlugin=task/none"
    echo "SchedulerType=sched/backfill"
    # sched_interval: the main scheduler's pass (default 60 s) starts requeued jobs.
    echo "SchedulerParameters=bf_interval=1,sched_interval=2"
    echo "SelectType=select/cons_tres"
    echo "SelectTypeParameters=CR_CPU"
    echo "SlurmdParameters=config_overrides"
    echo "EnforcePartLimits=ALL"
    echo "ReturnToService=2"
    echo "MpiDefault=none"
    echo "JobAcctGatherType=jobacct_gather/none"
    echo "AccountingStorageType=accounting_storage/none"
    echo "JobCompType=jobcomp/none"
    echo "KillWait=5"
    echo "MinJobAge=300"
    for k in $(seq 1 "$nodes"); do
      echo "NodeName=lnode$k NodeAddr=127.0.0.1 NodeHostname=$host Port=$((base + k)) CPUs=$cpus RealMemory=2000 State=UNKNOWN"
    done
    echo "PartitionName=local Nodes=lnode[1-$nodes] Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO"
  } > "$dir/slurm.conf"
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$dir/slurm.conf"
  for k in $(seq 1 "$nodes"); do
    mkdir -p "$dir/spool/lnode$k"
    slurmd -f "$dir/slurm.conf" -N "lnode$k"
  done
  # Wait until every node is idle.
  for _ in $(seq 1 100); do
    idle=$(sinfo -h -N -o '%t' 2>/dev/null | grep -c '^idle' || true)
    [[ "$idle" -ge "$nodes" ]] && { echo "local-cluster: $nodes nodes idle"; return 0; }
    sleep 0.2
  done
  echo "local-cluster: nodes did not come up; see $dir/log" >&2
  sinfo -N >&2 || true
  return 1
}

stop() {
  local pidfile pid
  for pidfile in "$dir"/slurmd.*.pid "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [[ -f "$pidfile" ]] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  env) print_env ;;
  *) echo "local-cluster.sh: unknown command '$cmd' (start, stop, env)" >&2; exit 2 ;;
esac

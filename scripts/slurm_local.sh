#!/usr/bin/env bash
# A private single-node Slurm on this machine (slurmctld + slurmd as root, auth/none), for the
# sweep test and the design study's figures. Everything lives in DIR: slurm.conf, state, spool,
# logs, pid files.
#
#   scripts/slurm_local.sh start DIR   # writes DIR/slurm.conf, starts both daemons, waits until
#                                      # the node is idle; exit 77 (skip) when they cannot start
#   export SLURM_CONF=DIR/slurm.conf   # then sbatch, squeue, scontrol talk to it
#   scripts/slurm_local.sh stop DIR    # stops the daemons it started (by their pid files)
#
# SLURM_LOCAL_PORT (default 16817) and the next port are the daemons' ports.
set -euo pipefail
action=${1:?usage: slurm_local.sh start|stop DIR}
dir=${2:?usage: slurm_local.sh start|stop DIR}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
port=${SLURM_LOCAL_PORT:-16817}

stop() {
  for daemon in slurmd slurmctld; do
    local pidfile="$dir/$daemon.pid"
    [ -s "$pidfile" ] || continue
    local pid
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

skip() {
  echo "SKIP: $1" >&2
  stop
  exit 77
}

write_conf() {
  mkdir -p "$dir/state" "$dir/spool"
  cat >"$dir/slurm.conf" <<CONF
ClusterName=omni3d-local
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/none
CredType=cred/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  for tool in slurmctld slurmd sbatch sinfo scontrol; do
    command -v "$tool" >/dev/null || [ -x "/usr/sbin/$tool" ] || skip "$tool is not installed"
  done
  [ "$(id -u)" = 0 ] || skip "the private Slurm runs its daemons as root"
  write_conf
  export SLURM_CONF="$dir/slurm.conf"
  PATH="$PATH:/usr/sbin"
  slurmctld -f "$SLURM_CONF" -i >"$dir/slurmctld.out" 2>&1 || skip "slurmctld did not start ($dir/slurmctld.log)"
  slurmd -f "$SLURM_CONF" -N localhost >"$dir/slurmd.out" 2>&1 || skip "slurmd did not start ($dir/slurmd.log)"
  for _ in $(seq 100); do
    state=$(sinfo -h -N -o %T 2>/dev/null || true)
    if [ "$state" = idle ]; then return 0; fi
    sleep 0.2
  done
  skip "the node did not come up (state '${state:-none}', see $dir/slurmctld.log, $dir/slurmd.log)"
}

case "$action" in
  start) start ;;
  stop) stop ;;
  *) echo "usage: slurm_local.sh start|stop DIR" >&2; exit 2 ;;
esac

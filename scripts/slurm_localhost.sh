#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, on the loopback address only, for the study
# integration test (scripts/ci_slurm.sh; docs/studies.md §Slurm).
#
#   scripts/slurm_localhost.sh start DIR    write DIR/slurm.conf for this host (hostname -s, its
#                                           CPUs), start munged (unless one answers already),
#                                           slurmctld and slurmd; wait until the node is idle
#   scripts/slurm_localhost.sh stop DIR     end the daemons this script started (by their pid files)
#
# Then point the Slurm commands at it:  export SLURM_CONF=DIR/slurm.conf
# Everything (state, spool, logs, pid files) stays in DIR; /etc/slurm is not touched. The daemons
# run as root (as the tests do in CI), on ports 16817/16818 so as not to meet a real cluster's.
# Needs the Debian packages slurmctld, slurmd, slurm-client and munge (scripts/install_deps.sh).
set -euo pipefail
usage="usage: $0 start|stop DIR"
cmd=${1:?$usage}
dir=${2:?$usage}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
conf=$dir/slurm.conf
host=$(hostname -s)

stop_pid_file() {   # ends the process whose id the file holds, if it still runs
  local f=$1
  [ -s "$f" ] || return 0
  local pid
  pid=$(cat "$f")
  if kill -0 "$pid" 2>/dev/null; then
    kill "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  fi
  rm -f "$f"
}

case $cmd in
start)
  [ "$(id -u)" -eq 0 ] || { echo "$0: needs root (the Slurm daemons run as root here)" >&2; exit 1; }
  # munge: the credentials between the Slurm commands and daemons.
  if ! munge -n </dev/null 2>/dev/null | unmunge >/dev/null 2>&1; then
    install -d -o munge -g munge -m 0755 /run/munge
    install -d -o munge -g munge -m 0700 /var/log/munge /var/lib/munge /etc/munge
    if [ ! -s /etc/munge/munge.key ]; then
      runuser -u munge -- mungekey --create --keyfile=/etc/munge/munge.key
    fi
    rm -f /run/munge/munged.pid
    runuser -u munge -- /usr/sbin/munged
    # keep our own copy of its pid for `stop`
    for _ in $(seq 50); do [ -s /run/munge/munged.pid ] && break; sleep 0.1; done
    cp /run/munge/munged.pid "$dir/munged.pid"
    munge -n </dev/null | unmunge >/dev/null
  fi
  mkdir -p "$dir/state" "$dir/spool"
  cpus=$(nproc)
  cat > "$conf" <<CONF
# One-node Slurm on $host, loopback only (written by scripts/slurm_localhost.sh)
ClusterName=spinesim-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
CommunicationParameters=NoCtldInAddrAny,NoInAddrAny
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$conf
  slurmctld -f "$conf"
  slurmd -f "$conf" -N "$host"
  for _ in $(seq 300); do
    state=$(sinfo -h -N -o %t 2>/dev/null || true)
    case $state in idle*|mix*|alloc*) echo "slurm on $host is up: export SLURM_CONF=$conf"; exit 0 ;; esac
    sleep 0.1
  done
  echo "$0: the node did not come up (state '${state:-none}'); see $dir/slurmctld.log and $dir/slurmd.log" >&2
  exit 1
  ;;
stop)
  stop_pid_file "$dir/slurmd.pid"
  stop_pid_file "$dir/slurmctld.pid"
  stop_pid_file "$dir/munged.pid"
  ;;
*)
  echo "$usage" >&2
  exit 2
  ;;
esac

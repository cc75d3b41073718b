#!/usr/bin/env bash
# A throwaway one-machine Slurm cluster (munged, slurmctld, slurmd) living
# entirely in one directory, on localhost only: for trying the farm scripts
# and for tests/farm/test_slurm_farm.sh. It uses none of /etc/slurm,
# /etc/munge, /run/munge or systemd, and its ports are free ones picked at
# start, so it runs beside a real cluster and beside other copies of itself.
#   tools/slurm/local_cluster.sh start DIR [--stop-with PID]
#                                            # DIR must not exist or be empty
#   export SLURM_CONF=DIR/slurm.conf         # then sbatch, squeue, ... use it
#   tools/slurm/local_cluster.sh stop DIR    # stops all three daemons
# start exits 0 once the node is idle, 3 when the daemons cannot be started
# (their logs are printed), 2 on bad arguments. stop always exits 0.
# --stop-with PID: a watchdog stops the cluster once process PID is gone, so
# that a test killed outright (a ctest timeout) leaves no daemon behind.
set -euo pipefail

usage() {
  sed -n '7,10s/^# \{0,1\}//p' "${BASH_SOURCE[0]}" >&2
  exit 2
}
(($# == 2 || $# == 4)) || usage
action=$1 dir=$2 owner=""
if (($# == 4)); then
  [[ $action == start && $3 == --stop-with && $4 =~ ^[0-9]+$ ]] || usage
  owner=$4
fi

# waits up to $1 seconds for the command after it to succeed
wait_for() {
  local seconds=$1 start=$SECONDS
  shift
  until "$@" >/dev/null 2>&1; do
    ((SECONDS - start < seconds)) || return 1
    sleep 0.2
  done
}

free_ports() { # two free TCP ports on 127.0.0.1, chosen by the kernel
  python3 -c '
import socket
sockets = [socket.socket() for _ in range(2)]
for s in sockets:
    s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in sockets])'
}

write_slurm_conf() {
  local user cpus
  user=$(id -un)
  cpus=$(nproc)
  read -r ctld_port slurmd_port < <(free_ports)
  cat >"$dir/slurm.conf" <<CONF
# written by tools/slurm/local_cluster.sh: a one-node cluster in $dir
ClusterName=myofem-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$dir/plugstack.conf
MailProg=/bin/true
# no cgroups in containers: track processes by their parents, no task binding
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
# the node is what nproc says, whatever the sockets and cores behind it
SlurmdParameters=config_overrides
# finished jobs stay visible to scontrol for 5 minutes (no accounting here)
MinJobAge=300
# a cancelled job's processes get SIGKILL 5 s after SIGTERM
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
}

print_logs() {
  local log
  for log in "$dir"/log/*; do
    [ -s "$log" ] || continue
    echo "---- $log (last lines)" >&2
    tail -n 15 "$log" >&2
  done
}

# munged wants the directories above its socket open to all (o+x: a
# mktemp -d directory needs chmod 755) and its key readable by its user only
start_munge() {
  chmod 755 "$dir"
  mkdir -p "$dir/munge" "$dir/munge-key"
  chmod 755 "$dir/munge"
  chmod 700 "$dir/munge-key"
  dd if=/dev/urandom of="$dir/munge-key/munge.key" bs=1024 count=1 status=none
  chmod 600 "$dir/munge-key/munge.key"
  munged --key-file="$dir/munge-key/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge-key/munged.seed" </dev/null >"$dir/log/munged.stderr" 2>&1 || return 1
  wait_for 10 munge -S "$dir/munge/munge.socket" -n
}

# slurmctld and slurmd, on fresh ports; false when they do not come up
start_slurm() {
  write_slurm_conf
  # the daemons' own stdio goes to files: none may hold the caller's pipes open
  slurmctld </dev/null >"$dir/log/slurmctld.stderr" 2>&1 || return 1
  slurmd -N localhost </dev/null >"$dir/log/slurmd.stderr" 2>&1 || return 1
  wait_for 30 bash -c '[ "$(sinfo -h -n localhost -o %t)" = idle ]'
}

# the pid in pidfile $1 when that process is still program $2 (not a reused pid)
live_pid() {
  local pid
  [ -s "$1" ] || return 1
  pid=$(cat "$1")
  [[ $pid =~ ^[0-9]+$ ]] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$2" ] && echo "$pid"
}
terminate() { # terminate PIDFILE PROGRAM: TERM, then KILL after 5 s
  local pid
  pid=$(live_pid "$1" "$2") || return 0
  kill -TERM "$pid" 2>/dev/null || true
  wait_for 5 bash -c "! kill -0 $pid" || kill -KILL "$pid" 2>/dev/null || true
}

# cancels every job (their processes die with them), then stops the daemons
stop_slurm() {
  local pid
  if pid=$(live_pid "$dir/slurmctld.pid" slurmctld); then
    scancel --user="$(id -un)" >/dev/null 2>&1 || true
    wait_for 15 bash -c '[ -z "$(squeue -h -t running,completing,configuring -o %i)" ]' || true
    scontrol shutdown >/dev/null 2>&1 || true
    wait_for 10 bash -c "! kill -0 $pid 2>/dev/null" || true
  fi
  terminate "$dir/slurmd.pid" slurmd
  terminate "$dir/slurmctld.pid" slurmctld
}
stop_munge() { terminate "$dir/munge/munged.pid" munged; }

export SLURM_CONF="$dir/slurm.conf"
case $action in
  start)
    for program in munged munge slurmctld slurmd sinfo scontrol python3; do
      if ! command -v "$program" >/dev/null 2>&1; then
        echo "local_cluster: $program is not installed (apt-get install slurm-wlm munge)" >&2
        exit 3
      fi
    done
    mkdir -p "$dir"
    [ -z "$(ls -A "$dir")" ] || { echo "local_cluster: $dir is not empty" >&2; exit 2; }
    dir=$(cd "$dir" && pwd)
    export SLURM_CONF="$dir/slurm.conf"
    mkdir -p "$dir/state" "$dir/spool" "$dir/log"
    : >"$dir/plugstack.conf"
    if ! start_munge; then
      echo "local_cluster: munged did not start" >&2
      print_logs
      stop_munge
      exit 3
    fi
    # a port taken between choosing it and binding it: try again on others
    for attempt in 1 2 3; do
      if start_slurm; then
        if [ -n "$owner" ]; then
          # detached (own session, no terminal), so killing the owner's process tree spares it
          setsid bash -c 'while kill -0 "$1" 2>/dev/null; do sleep 1; done; "$2" stop "$3"' \
            watchdog "$owner" "$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")" "$dir" \
            </dev/null >/dev/null 2>&1 &
        fi
        echo "local_cluster: node localhost idle; export SLURM_CONF=$SLURM_CONF"
        exit 0
      fi
      echo "local_cluster: slurm did not come up (attempt $attempt)" >&2
      print_logs
      stop_slurm
      rm -rf "$dir/state"/* "$dir/spool"/*
    done
    stop_munge
    exit 3
    ;;
  stop)
    [ -d "$dir" ] || exit 0
    dir=$(cd "$dir" && pwd)
    export SLURM_CONF="$dir/slurm.conf"
    stop_slurm
    stop_munge
    exit 0
    ;;
  *) usage ;;
esac

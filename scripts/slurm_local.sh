#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for `pace farm` and its tests: Debian's slurm-wlm 22.05
# and munge, run as root without systemd or cgroups.
#
#   scripts/slurm_local.sh start    # munged, slurmctld -D, slurmd -D; waits until sinfo says idle
#   scripts/slurm_local.sh status   # exit 0 when all three daemons run, 1 otherwise
#   scripts/slurm_local.sh stop     # cancels the cluster's jobs, stops the daemons it started
#   eval "$(scripts/slurm_local.sh env)"   # SLURM_CONF for sbatch, squeue, scontrol, scancel, pace farm
#
# Everything lives under one root, PACE_SLURM_ROOT (default /tmp/pace-slurm): configuration, munge
# key and socket, state, spool, logs and pid files. Its ports are chosen from the root's name among
# free ones, so several clusters (several build trees, several people) can run side by side; none
# of them touches /etc/slurm, /etc/munge or the system's munged. Only processes whose pid file is
# under the root are ever stopped.
set -euo pipefail

root=${PACE_SLURM_ROOT:-/tmp/pace-slurm}
conf=$root/etc/slurm.conf
munge_socket=$root/munge/munge.socket
daemons=(slurmd slurmctld munged)  # in the order they are stopped

die() {
  echo "slurm_local: $*" >&2
  exit 1
}

pid_file() { echo "$root/run/$1.pid"; }

# The daemon's pid, when its pid file names a live process started with this root's files.
running_pid() {
  local file pid
  file=$(pid_file "$1")
  [ -f "$file" ] || return 1
  pid=$(cat "$file")
  [[ $pid =~ ^[0-9]+$ ]] || return 1
  [ -r "/proc/$pid/cmdline" ] || return 1
  tr '\0' ' ' <"/proc/$pid/cmdline" | grep -qF -- "$root/" || return 1
  echo "$pid"
}

all_running() {
  local d
  for d in "${daemons[@]}"; do running_pid "$d" >/dev/null || return 1; done
}

port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# Two consecutive free ports, starting from a number derived from the root's path.
choose_ports() {
  local port
  port=$((20000 + $(printf '%s' "$root" | cksum | cut -d' ' -f1) % 20000))
  for _ in $(seq 1 200); do
    if ! port_in_use "$port" && ! port_in_use $((port + 1)); then
      echo "$port"
      return
    fi
    port=$((port + 2))
  done
  die "no two free ports found for slurmctld and slurmd"
}

write_configuration() {
  local host cpus port
  host=$(hostname -s)
  cpus=$(nproc)
  port=$(choose_ports)
  cat >"$conf" <<EOF
# One-node cluster written by scripts/slurm_local.sh; state, spool and logs under $root.
ClusterName=pace-local
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$root/state
SlurmdSpoolDir=$root/spool
SlurmctldPidFile=$root/run/slurmctld.slurm.pid
SlurmdPidFile=$root/run/slurmd.slurm.pid
SlurmctldLogFile=$root/log/slurmctld.log
SlurmdLogFile=$root/log/slurmd.log
# No cgroups in a container: processes tracked by parent pid, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
# CPUs are the consumable resource: otherwise a job takes all the node's memory and tasks run one by one.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# A node that was down comes back as soon as it registers with a valid configuration.
ReturnToService=2
SchedulerType=sched/backfill
# Schedule a job as soon as it is submitted or a CPU frees up, not on the next timed pass.
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  # slurm 22.05 reads cgroup.conf beside slurm.conf even with proctrack/linuxproc, and fails to start
  # slurmd in a container unless told to use the v1 plugin.
  cat >"$root/etc/cgroup.conf" <<EOF
CgroupPlugin=cgroup/v1
IgnoreSystemd=yes
EOF
}

start_munged() {
  local key=$root/munge/munge.key
  # A fresh key for this cluster only; munged insists that only its user can read it.
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
  chmod 0400 "$key"
  munged --force --socket="$munge_socket" --key-file="$key" --pid-file="$root/run/munged.pid" \
    --log-file="$root/log/munged.log" --seed-file="$root/munge/munged.seed"
  for _ in $(seq 1 100); do
    [ -S "$munge_socket" ] && running_pid munged >/dev/null && return
    sleep 0.1
  done
  die "munged did not start; see $root/log/munged.log"
}

# Runs a daemon in the foreground (-D) in the background of this script, recording its pid.
start_daemon() {
  local name=$1
  shift
  nohup "$@" >>"$root/log/$name.out" 2>&1 </dev/null &
  echo $! >"$(pid_file "$name")"
}

wait_until_idle() {
  local state=""
  for _ in $(seq 1 120); do
    state=$(SLURM_CONF=$conf sinfo -h -o '%T' 2>/dev/null | head -n 1 || true)
    [ "$state" = "idle" ] && return
    for d in slurmctld slurmd; do
      running_pid "$d" >/dev/null || die "$d stopped; see $root/log/$d.log and $root/log/$d.out"
    done
    sleep 0.5
  done
  die "the node did not become idle (sinfo says \"$state\"); see $root/log/"
}

start() {
  if all_running; then
    echo "slurm_local: already running under $root"
    return
  fi
  # Half a cluster (a crash, a reboot) is stopped before a fresh start.
  stop >/dev/null
  [ ${#root} -lt 90 ] || die "PACE_SLURM_ROOT \"$root\" is too long for munge's socket path (keep it under 90 characters)"
  command -v slurmctld >/dev/null && command -v munged >/dev/null ||
    die "slurm-wlm and munge are not installed (bash scripts/setup.sh installs them)"
  rm -rf "$root"
  mkdir -p "$root"/{etc,munge,state,spool,log,run}
  chmod 0700 "$root/munge"
  write_configuration
  start_munged
  start_daemon slurmctld slurmctld -D -f "$conf"
  start_daemon slurmd slurmd -D -f "$conf"
  wait_until_idle
  echo "slurm_local: one node ($(hostname -s), $(nproc) CPUs) idle under $root"
  echo "export SLURM_CONF=$conf"
}

stop_daemon() {
  local name=$1 pid
  pid=$(running_pid "$name") || {
    rm -f "$(pid_file "$name")"
    return 0
  }
  kill -TERM "$pid" 2>/dev/null || true
  for _ in $(seq 1 100); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
  rm -f "$(pid_file "$name")"
  echo "slurm_local: stopped $name ($pid)"
}

stop() {
  if running_pid slurmctld >/dev/null; then
    # Jobs first, so that no job step outlives its slurmd.
    SLURM_CONF=$conf scancel --user="$(id -un)" 2>/dev/null || true
    for _ in $(seq 1 50); do
      [ -z "$(SLURM_CONF=$conf squeue -h -t running,completing 2>/dev/null)" ] && break
      sleep 0.2
    done
  fi
  local d
  for d in "${daemons[@]}"; do stop_daemon "$d"; done
}

status() {
  local d pid up=0
  for d in munged slurmctld slurmd; do
    if pid=$(running_pid "$d"); then
      echo "$d: running ($pid)"
    else
      echo "$d: stopped"
      up=1
    fi
  done
  if [ "$up" -eq 0 ]; then
    SLURM_CONF=$conf sinfo
    echo "export SLURM_CONF=$conf"
  fi
  return $up
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *)
    echo "usage: [PACE_SLURM_ROOT=DIR] $0 start|stop|status|env" >&2
    exit 2
    ;;
esac

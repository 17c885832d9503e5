#!/usr/bin/env bash
# Starts or stops a one-node Slurm cluster on this machine, for trying the campaign
# Slurm path (and for tests/it/campaign_slurm.rs). Needs root and Debian's slurm-wlm and
# munge packages; installs nothing.
#
#   scripts/slurm_local.sh start    # prints the SLURM_CONF to export
#   scripts/slurm_local.sh stop
#
# The cluster lives in $SWARMSIM_SLURM_DIR (default /tmp/swarmsim-slurm): slurm.conf,
# state, logs. ProctrackType=proctrack/linuxproc and TaskPlugin=task/none, with no
# cgroup.conf, so it runs where cgroups cannot be managed (containers).
set -euo pipefail

dir="${SWARMSIM_SLURM_DIR:-/tmp/swarmsim-slurm}"
conf="$dir/slurm.conf"

need() {
    command -v "$1" >/dev/null 2>&1 || { echo "error: $1 not found; install slurm-wlm and munge" >&2; exit 1; }
}

stop() {
    for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munged.pid"; do
        if [[ -s "$pidfile" ]]; then
            pid="$(cat "$pidfile")"
            kill "$pid" 2>/dev/null || true
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
            rm -f "$pidfile"
        fi
    done
}

start() {
    [[ "$(id -u)" == 0 ]] || { echo "error: run as root" >&2; exit 1; }
    need slurmctld; need slurmd; need munged; need sbatch
    stop
    mkdir -p "$dir/ctld" "$dir/spool"
    host="$(hostname -s)"
    # The node line as slurmd sees this machine (CPUs, sockets, memory).
    node="$(slurmd -C | head -n 1)"
    cat > "$conf" <<CONF
ClusterName=swarmsim
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$dir/ctld
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
$node State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
    # munged runs as its own user, with its socket and key where the package put them.
    mkdir -p /run/munge
    chown munge:munge /run/munge
    [[ -s /etc/munge/munge.key ]] || { echo "error: /etc/munge/munge.key missing (reinstall munge)" >&2; exit 1; }
    # A munged already serving the socket is shared; only one started here is stopped.
    if ! munge -n >/dev/null 2>&1; then
        runuser -u munge -- /usr/sbin/munged --pid-file=/run/munge/munged.pid
        cp /run/munge/munged.pid "$dir/munged.pid"
    fi
    SLURM_CONF="$conf" slurmctld -c
    SLURM_CONF="$conf" slurmd
    for _ in $(seq 100); do
        if SLURM_CONF="$conf" sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then
            echo "export SLURM_CONF=$conf"
            return 0
        fi
        sleep 0.2
    done
    echo "error: the node did not come up; see $dir/slurmctld.log and $dir/slurmd.log" >&2
    SLURM_CONF="$conf" sinfo >&2 || true
    exit 1
}

case "${1:-}" in
    start) start ;;
    stop) stop ;;
    *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac

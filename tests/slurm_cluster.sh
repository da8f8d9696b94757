#!/usr/bin/env bash
# Start and stop a real, throwaway, single-node Slurm cluster that lives
# entirely under one folder, for the tests that submit work through Slurm.
#
#   tests/slurm_cluster.sh start DIR   start munged, slurmctld and slurmd under
#                                      DIR and wait until the node is idle; print
#                                      one line "SLURM_CONF=DIR/slurm.conf"
#   tests/slurm_cluster.sh stop DIR    stop what "start DIR" started (by the
#                                      process ids recorded under DIR)
#   tests/slurm_cluster.sh available   exit 0 if everything needed is installed
#
# A caller exports the printed SLURM_CONF=... before running sbatch, squeue,
# scontrol or scancel; those then talk to this cluster only.  There is no
# accounting database, so sacct does not work: finished jobs stay visible to
# "squeue -t all" and "scontrol show job" for MinJobAge seconds, and every
# finished job is appended to DIR/log/jobcomp.log.
#
# Jobs run as their submitter, in the submitter's working folder, and write
# slurm-JOBID.out there unless given --output.  Every "start" begins with an
# empty queue (job ids restart at 1) and fresh logs.
#
# It must run as root (munged and slurmd run as root).  It needs no systemd
# and writes nothing outside DIR, except a short-named folder under /tmp when
# DIR is too long for Unix socket paths; "stop" removes that folder again.
#
# Under DIR: slurm.conf, log/ (daemon output, slurmctld.log, slurmd.log,
# jobcomp.log), pids/ (the process ids "stop" uses), run/ (sockets, spool),
# state/ (slurmctld state) and munge/ (the key of this cluster's munged).
#
# Environment:
#   SLURM_CLUSTER_TIMEOUT  seconds "start" waits for the node to be idle (30)

set -u
set -o pipefail

readonly START_TIMEOUT=${SLURM_CLUSTER_TIMEOUT:-30}
# Seconds "stop" waits for a daemon to exit after SIGTERM before SIGKILL.
readonly STOP_GRACE=5
# Every process started here carries this variable, set to DIR, so that
# processes the daemons leave behind (slurmstepd) can be found by "stop".
readonly MARKER=TEST_SLURM_CLUSTER_DIR
# Unix socket paths are limited to 107 characters.  slurmstepd puts sockets
# named NODE_JOBID.STEPID (the node name plus up to 20 characters) into the
# slurmd spool folder SOCKET_DIR/slurmd, and munged puts its socket into
# SOCKET_DIR too.
readonly SOCKET_PATH_MAX=107

readonly REQUIRED_PROGRAMS=(munged munge unmunge slurmctld slurmd sinfo scontrol squeue sbatch scancel setsid nproc)

log() { printf 'slurm_cluster: %s\n' "$*" >&2; }

usage() {
    echo "usage: $0 start DIR | stop DIR | available" >&2
    exit 2
}

# Report missing programs; return non-zero if any is missing.
check_available() {
    local missing=() prog
    for prog in "${REQUIRED_PROGRAMS[@]}"; do
        command -v "$prog" >/dev/null 2>&1 || missing+=("$prog")
    done
    if ((${#missing[@]})); then
        echo "missing programs: ${missing[*]}" >&2
        return 1
    fi
    if ((EUID != 0)); then
        echo "must run as root" >&2
        return 1
    fi
    return 0
}

# Set the global path names for the cluster under $1.
set_paths() {
    local dir=$1
    if [[ -z $dir || $dir =~ [[:space:]] || $dir == *[\'\"\#=,]* ]]; then
        log "DIR must be non-empty and free of spaces, quotes, '#', '=' and ','"
        exit 2
    fi
    if [[ ! -d $dir ]]; then
        [[ $COMMAND == start ]] || exit 0   # nothing was ever started there
        mkdir -p -- "$dir" || exit 1
    fi
    DIR=$(cd -- "$dir" && pwd -P) || exit 1
    CONF=$DIR/slurm.conf
    PID_DIR=$DIR/pids
    LOG_DIR=$DIR/log
    STATE_DIR=$DIR/state
    MUNGE_DIR=$DIR/munge
    NODE=$(hostname -s 2>/dev/null || uname -n)
    NODE=${NODE%%.*}
    # Folder holding the Unix sockets: DIR itself, or a short folder under
    # /tmp (named in DIR/socket_dir) if DIR is too deep for socket paths.
    SOCKET_DIR=$DIR/run
    if [[ -f $DIR/socket_dir ]]; then
        SOCKET_DIR=$(<"$DIR/socket_dir")
    fi
}

# True if process $1 exists and has not exited (zombies count as exited).
proc_alive() {
    local stat
    [[ $1 =~ ^[0-9]+$ ]] || return 1
    read -r stat 2>/dev/null <"/proc/$1/stat" || return 1
    stat=${stat##*) }
    [[ ${stat:0:1} != [ZX] ]]
}

# True if process $1 belongs to the cluster in DIR: it was started by this
# script (it carries the marker variable), or it is a slurmstepd forked by
# our slurmd (slurmstepd gets a fresh environment, but keeps our slurmd log
# open).
is_ours() {
    local pid=$1 entry fd comm=""
    local -a environment=()
    proc_alive "$pid" || return 1
    mapfile -d '' -t environment 2>/dev/null <"/proc/$pid/environ"
    for entry in "${environment[@]}"; do
        [[ $entry == "$MARKER=$DIR" ]] && return 0
    done
    read -r comm 2>/dev/null <"/proc/$pid/comm"
    [[ $comm == slurmstepd ]] || return 1
    for fd in "/proc/$pid/fd/"*; do
        [[ $fd -ef $LOG_DIR/slurmd.log ]] && return 0
    done
    return 1
}

# Process ids of all live processes of the cluster in DIR (the daemons and
# slurmstepd), plus all of their descendants (the jobs).
our_processes() {
    local -A parent_of=() ours=()
    local stat pid rest ppid changed
    for stat in /proc/[0-9]*/stat; do
        pid=${stat#/proc/}
        pid=${pid%/stat}
        read -r rest 2>/dev/null <"$stat" || continue
        rest=${rest##*) }          # skip "pid (comm) ", comm may hold spaces
        read -r _ ppid _ <<<"$rest"
        parent_of[$pid]=$ppid
        is_ours "$pid" && ours[$pid]=1
    done
    changed=1
    while ((changed)); do
        changed=0
        for pid in "${!parent_of[@]}"; do
            if [[ -z ${ours[$pid]:-} && -n ${ours[${parent_of[$pid]}]:-} ]]; then
                ours[$pid]=1
                changed=1
            fi
        done
    done
    [[ -n ${ours[$$]:-} ]] && unset "ours[$$]"
    echo "${!ours[@]}"
}

# Wait up to $1 tenths of a second for the processes $2... to exit; leaves
# those still alive in the global array "alive"; returns 0 when none is.
wait_gone() {
    local tenths=$1 pid i
    shift
    for ((i = 0; i < tenths; i++)); do
        alive=()
        for pid in "$@"; do
            proc_alive "$pid" && alive+=("$pid")
        done
        ((${#alive[@]})) || return 0
        sleep 0.1
    done
    return 1
}

# Send TERM to the given processes, wait up to STOP_GRACE seconds, then KILL
# those still alive and wait for them to disappear.
terminate() {
    local pids=("$@")
    ((${#pids[@]})) || return 0
    kill -TERM "${pids[@]}" 2>/dev/null
    wait_gone $((STOP_GRACE * 10)) "${pids[@]}" && return 0
    log "killing unresponsive processes: ${alive[*]}"
    kill -KILL "${alive[@]}" 2>/dev/null
    wait_gone 50 "${pids[@]}" && return 0
    log "processes did not exit: ${alive[*]}"
}

# Stop the daemon recorded in pid file DIR/pids/$1.pid (if it runs).
stop_daemon() {
    local name=$1 pid
    pid=$(recorded_pid "$name")
    if is_ours "$pid"; then
        terminate "$pid"
    fi
    rm -f -- "$PID_DIR/$name.pid"
}

# Stop everything started for DIR.  Safe to call after a partial start.
do_stop() {
    local pid leftovers
    # Cancel jobs first, while the daemons still run, so that their processes
    # are killed by Slurm rather than left behind.
    pid=$(recorded_pid slurmctld)
    if [[ -f $CONF ]] && is_ours "$pid"; then
        export SLURM_CONF=$CONF
        local jobs i
        jobs=$(timeout 5 squeue -h -o %A 2>/dev/null)
        if [[ -n $jobs ]]; then
            # shellcheck disable=SC2086  # one word per job id
            timeout 5 scancel $jobs >/dev/null 2>&1
            for ((i = 0; i < 50; i++)); do
                [[ -z $(timeout 5 squeue -h -o %A 2>/dev/null) ]] && break
                sleep 0.1
            done
        fi
    fi
    stop_daemon slurmd
    stop_daemon slurmctld
    stop_daemon munged
    # Anything else carrying our marker, e.g. a slurmstepd orphaned by a
    # daemon killed above, and the job processes below it.
    read -r -a leftovers <<<"$(our_processes)"
    if ((${#leftovers[@]})); then
        log "stopping leftover processes: ${leftovers[*]}"
        terminate "${leftovers[@]}"
    fi
    # Remove the short socket folder under /tmp, if one was made.
    if [[ -f $DIR/socket_dir ]]; then
        if [[ $SOCKET_DIR == /tmp/slurm_cluster.* ]]; then
            rm -rf -- "$SOCKET_DIR"
        fi
        rm -f -- "$DIR/socket_dir"
    fi
    # munged leaves its socket behind only when it was killed.
    rm -f -- "$DIR/run/munge.socket" "$DIR/run/munge.socket.lock"
    return 0
}

# True if nothing is bound to TCP port $1 on this machine.
port_free() {
    local port=$1
    if command -v ss >/dev/null 2>&1; then
        [[ -z $(ss -Htan "( sport = :$port )" 2>/dev/null) ]]
    else
        ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null
    fi
}

# Choose two consecutive free ports; sets CTLD_PORT and SLURMD_PORT.
pick_ports() {
    local try base
    for ((try = 0; try < 50; try++)); do
        base=$((20000 + RANDOM % 20000))
        if port_free "$base" && port_free $((base + 1)); then
            CTLD_PORT=$base
            SLURMD_PORT=$((base + 1))
            return 0
        fi
    done
    log "no free port pair found"
    return 1
}

# Memory (MB) to declare for the node: half of the machine's, at most 4000.
node_memory() {
    local total_kb mb
    total_kb=$(awk '/^MemTotal:/ {print $2}' /proc/meminfo 2>/dev/null)
    mb=$(( ${total_kb:-2048000} / 1024 / 2 ))
    ((mb > 4000)) && mb=4000
    ((mb < 100)) && mb=100
    echo "$mb"
}

write_config() {
    local cpus memory
    cpus=$(nproc)
    memory=$(node_memory)
    : >"$DIR/plugstack.conf"
    cat >"$CONF" <<EOF
# Single-node test cluster, written by tests/slurm_cluster.sh.
ClusterName=testcluster
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root

# MUNGE: our own munged, reached through its socket under DIR.
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCKET_DIR/munge.socket

# No cgroups, no accounting, no MPI: plain processes on one machine.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$LOG_DIR/jobcomp.log
MpiDefault=none
SwitchType=switch/none
PlugStackConfig=$DIR/plugstack.conf

# One CPU per task, so array tasks run side by side.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU

# Start jobs quickly.  slurmctld acts on submissions and completions in a
# loop that runs once a second, and by default waits batch_sched_delay=3
# seconds between such passes for batch jobs; the periodic passes of the main
# scheduler (sched_interval) and of backfill (bf_interval) default to 60 and
# 30 seconds.  With these values a job starts 0 to 1 second after a CPU is
# free; 1 second is the smallest interval Slurm accepts.
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0,sched_interval=1,bf_interval=1
# Cancelled jobs get SIGKILL 2 seconds after SIGTERM (default 30).
KillWait=2
# Finished jobs stay visible to squeue and scontrol for 10 minutes.
MinJobAge=600
# A node that was down comes back as soon as its slurmd registers.
ReturnToService=2
# Trust the node line below rather than the hardware slurmd detects.
SlurmdParameters=config_overrides

# Everything stays under DIR.
StateSaveLocation=$STATE_DIR
SlurmdSpoolDir=$SOCKET_DIR/slurmd
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$LOG_DIR/slurmctld.log
SlurmdLogFile=$LOG_DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
LogTimeFormat=iso8601_ms
MailProg=/bin/true

NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
}

# Start "$@" in the background in its own session, marked as ours, with its
# output in DIR/log/NAME.out and its pid in DIR/pids/NAME.pid.  Descriptors
# other than 0-2 are closed, so that a caller reading our output through a
# pipe is not kept waiting by a daemon holding that pipe open.
launch() {
    local name=$1
    shift
    (
        for fd in /proc/self/fd/*; do
            fd=${fd##*/}
            ((fd > 2)) && eval "exec $fd>&-"
        done
        exec env "$MARKER=$DIR" setsid "$@"
    ) </dev/null >>"$LOG_DIR/$name.out" 2>&1 &
    echo $! >"$PID_DIR/$name.pid"
}

# The process id recorded in DIR/pids/$1.pid, or nothing.
recorded_pid() {
    [[ -f $PID_DIR/$1.pid ]] && cat -- "$PID_DIR/$1.pid"
}

# True if the daemon recorded in DIR/pids/$1.pid still runs.  It is a child
# of this script, so its pid cannot have been reused; it may not have reached
# exec yet, so it need not carry the marker.
alive() {
    proc_alive "$(recorded_pid "$1")"
}

# Wait until "$2..." succeeds, failing early if daemon $1 dies or time is up.
wait_for() {
    local name=$1
    shift
    while ((SECONDS < DEADLINE)); do
        "$@" >/dev/null 2>&1 && return 0
        if ! alive "$name"; then
            log "$name exited during start"
            return 1
        fi
        sleep 0.1
    done
    log "timed out waiting for $name"
    return 1
}

munge_works() {
    munge -n -S "$SOCKET_DIR/munge.socket" | unmunge -S "$SOCKET_DIR/munge.socket"
}

controller_up() {
    SLURM_CONF=$CONF scontrol ping | grep -q 'is UP'
}

node_idle() {
    [[ $(SLURM_CONF=$CONF sinfo -h -N -n "$NODE" -o %t) == idle ]]
}

# Print the end of each daemon's output (a copy of its log, plus any error
# it printed before opening its log file) to stderr.
show_logs() {
    local f
    for f in "$LOG_DIR"/*.out; do
        [[ -s $f ]] || continue
        echo "----- $f (last 30 lines) -----" >&2
        tail -n 30 -- "$f" >&2
    done
}

do_start() {
    local name
    for name in munged slurmctld slurmd; do
        if is_ours "$(recorded_pid "$name")"; then
            log "a cluster is already running in $DIR ($name); stop it first"
            exit 1
        fi
    done
    # Clean up after an earlier run that was not stopped.
    do_stop

    umask 022
    # Fresh state and logs every time: job ids start again at 1.
    rm -rf -- "$STATE_DIR" "$DIR/run" "$PID_DIR" "$LOG_DIR"
    mkdir -p -- "$STATE_DIR" "$DIR/run" "$PID_DIR" "$LOG_DIR" "$MUNGE_DIR" || exit 1
    chmod 0755 -- "$MUNGE_DIR"

    # Sockets need short paths; use a folder under /tmp if DIR is too deep.
    SOCKET_DIR=$DIR/run
    if ((${#SOCKET_DIR} + ${#NODE} + 30 > SOCKET_PATH_MAX)); then
        SOCKET_DIR=$(mktemp -d /tmp/slurm_cluster.XXXXXX) || exit 1
        chmod 0755 -- "$SOCKET_DIR"
        echo "$SOCKET_DIR" >"$DIR/socket_dir"
    fi
    mkdir -p -- "$SOCKET_DIR/slurmd" || exit 1

    pick_ports || exit 1
    write_config

    # A MUNGE key of our own, readable by root only.
    local key=$MUNGE_DIR/munge.key
    rm -f -- "$key"
    if command -v mungekey >/dev/null 2>&1; then
        mungekey --create --keyfile="$key" >/dev/null 2>&1
    fi
    if [[ ! -s $key ]]; then
        dd if=/dev/urandom of="$key" bs=1 count=1024 status=none
    fi
    chmod 0400 -- "$key"

    DEADLINE=$((SECONDS + START_TIMEOUT))
    # --force: munged refuses folders it finds insecure (such as a parent
    # that others may write to) otherwise.  In the foreground it logs to its
    # standard error, DIR/log/munged.out.
    launch munged munged --foreground --force \
        --socket="$SOCKET_DIR/munge.socket" --key-file="$key" \
        --pid-file="$DIR/run/munged.pid" --log-file="$LOG_DIR/munged.log" \
        --seed-file="$MUNGE_DIR/munged.seed"
    if wait_for munged munge_works; then
        # -c: do not recover jobs or node states from an earlier run.
        launch slurmctld slurmctld -D -c -f "$CONF"
        if wait_for slurmctld controller_up; then
            launch slurmd slurmd -D -f "$CONF" -N "$NODE"
            if wait_for slurmd node_idle; then
                echo "SLURM_CONF=$CONF"
                return 0
            fi
        fi
    fi
    log "start failed in $DIR"
    if alive slurmctld; then
        SLURM_CONF=$CONF timeout 5 scontrol show node "$NODE" >&2 2>/dev/null
    fi
    show_logs
    do_stop
    exit 1
}

COMMAND=${1:-}
case $COMMAND in
start)
    (($# == 2)) || usage
    check_available || exit 1
    set_paths "$2"
    do_start
    ;;
stop)
    (($# == 2)) || usage
    set_paths "$2"
    do_stop
    ;;
available)
    (($# == 1)) || usage
    check_available
    ;;
*)
    usage
    ;;
esac

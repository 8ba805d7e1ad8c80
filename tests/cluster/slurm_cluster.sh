# A one-node Slurm cluster on the loopback address, for tests (source this file; bash only).
#
#   source tests/cluster/slurm_cluster.sh
#   slurm_cluster_check || exit 77          # not root, or slurm-wlm / munge missing: skip
#   trap slurm_cluster_stop EXIT
#   slurm_cluster_start "$(mktemp -d)"      # exports SLURM_CONF; sbatch, squeue, ... now work
#   ... sbatch ...
#   slurm_cluster_wait_idle 600             # until no job is pending or running
#   slurm_cluster_jobs                      # one line per finished job: id, name, state, exit code
#
# Everything lives in the folder given to slurm_cluster_start: the munge key, socket and log,
# slurm.conf, the controller's state, the node's spool, the daemons' logs and the job
# completion records (jobcomp/filetxt: the cluster's accounting, one line per finished job or
# array task). Nothing under /etc is read or changed, and the ports are free ones chosen at
# start, so two clusters (or a site's own Slurm) do not meet. The daemons run as root (that is
# what the test has), munged as the munge user, as it insists.
#
# Known to work in a container as root (Debian 12: slurm-wlm 22.05, munge 0.5.15): no cgroups
# are needed (proctrack/linuxproc, task/none), and the node takes the CPU count from this file
# instead of probing the hardware (SlurmdParameters=config_overrides).

# The binaries the cluster needs; slurm_cluster_check names the missing ones.
_slurm_cluster_tools=(munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo scancel)

# slurm_cluster_check: 0 if a cluster can be started here; otherwise prints why not (one line).
slurm_cluster_check() {
  if [ "$(id -u)" -ne 0 ]; then
    echo "slurm_cluster: needs root (munged runs as the munge user, the daemons as root)"
    return 1
  fi
  local missing=() tool
  for tool in "${_slurm_cluster_tools[@]}"; do
    command -v "$tool" >/dev/null 2>&1 || missing+=("$tool")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "slurm_cluster: missing ${missing[*]} (Debian: slurm-wlm munge; ./dev setup installs them)"
    return 1
  fi
  id munge >/dev/null 2>&1 || { echo "slurm_cluster: no user 'munge' (Debian package munge)"; return 1; }
}

# _slurm_cluster_free_port: a TCP port on 127.0.0.1 that nothing listens on right now.
_slurm_cluster_free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# _slurm_cluster_wait_for WHAT SECONDS COMMAND...: retries COMMAND every 0.2 s until it succeeds.
_slurm_cluster_wait_for() {
  local what=$1 seconds=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    if (( SECONDS >= deadline )); then
      echo "slurm_cluster: $what not ready after ${seconds} s" >&2
      return 1
    fi
    sleep 0.2
  done
}

# slurm_cluster_start DIR: writes the configuration into DIR (created if needed; the folders above
# it must be searchable by the munge user), starts munged, slurmctld and slurmd, and waits until
# the node is idle. Exports SLURM_CONF (for the clients, and through sbatch --export to the jobs)
# and SLURM_CLUSTER_DIR. On failure prints the daemons' logs and returns 1 (call
# slurm_cluster_stop to clean up).
slurm_cluster_start() {
  local dir=${1:?usage: slurm_cluster_start DIR}
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  SLURM_CLUSTER_DIR=$dir
  export SLURM_CLUSTER_DIR
  # munged checks the whole path of its files: every folder on it searchable by all (clients
  # reach the socket through it) and writable only by its owner; the key itself is 0600.
  chmod 0755 "$dir"
  if ! runuser -u munge -- test -x "$dir"; then
    echo "slurm_cluster: the munge user cannot reach $dir: make the folders above it searchable" \
         "(chmod o+x, e.g. a mktemp -d folder is 0700)" >&2
    return 1
  fi
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log" "$dir/run"
  chown munge:munge "$dir/munge"
  chmod 0755 "$dir/munge"

  runuser -u munge -- mungekey --create --keyfile="$dir/munge/munge.key" || return 1
  runuser -u munge -- munged --socket="$dir/munge/munge.socket" \
    --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" || {
    cat "$dir/munge/munged.log" >&2 2>/dev/null
    return 1
  }
  _slurm_cluster_wait_for "munged" 10 test -S "$dir/munge/munge.socket" || return 1

  local ctld_port slurmd_port cpus
  ctld_port=$(_slurm_cluster_free_port)
  slurmd_port=$(_slurm_cluster_free_port)
  while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(_slurm_cluster_free_port); done
  cpus=$(nproc)
  cat >"$dir/slurm.conf" <<EOF
# A one-node test cluster on 127.0.0.1 (tests/cluster/slurm_cluster.sh); generated, not edited.
ClusterName=grasptest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups: processes are tracked through /proc and tasks are not bound.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmdParameters=config_overrides
# The main scheduling loop every second (default 60 s) so that a job whose dependency is met
# starts at once; a job whose dependency can never be met is cancelled (slowly: the waits below
# do not wait for it).
SchedulerType=sched/backfill
SchedulerParameters=kill_invalid_depend,sched_interval=1,bf_interval=1
# Accounting without a database: one line per finished job or array task.
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=3600
KillWait=5
NodeName=node0 NodeAddr=127.0.0.1 NodeHostname=$(hostname -s) CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=node0 Default=YES MaxTime=INFINITE State=UP
EOF
  SLURM_CONF=$dir/slurm.conf
  export SLURM_CONF
  slurmctld -f "$SLURM_CONF" || { cat "$dir/log/slurmctld.log" >&2; return 1; }
  _slurm_cluster_wait_for "slurmctld" 30 scontrol ping || {
    cat "$dir/log/slurmctld.log" >&2
    return 1
  }
  slurmd -f "$SLURM_CONF" -N node0 || { cat "$dir/log/slurmd.log" >&2; return 1; }
  _slurm_cluster_node_idle() { [[ $(sinfo -h -n node0 -o %T) == idle* ]]; }
  _slurm_cluster_wait_for "node0 (idle)" 60 _slurm_cluster_node_idle || {
    sinfo -N -l >&2
    cat "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2
    return 1
  }
}

# slurm_cluster_wait_idle SECONDS: waits until no job is pending or running. Returns 1, printing
# the queue, on timeout or as soon as every job left waits on a dependency that can never be met
# (a job it needed failed; kill_invalid_depend cancels those only slowly).
slurm_cluster_wait_idle() {
  local seconds=${1:?usage: slurm_cluster_wait_idle SECONDS}
  local deadline=$((SECONDS + seconds)) queue
  while queue=$(squeue -h -o '%i %j %T %r') && [ -n "$queue" ]; do
    if ! grep -qv ' DependencyNeverSatisfied$' <<<"$queue"; then
      echo "slurm_cluster: the jobs left can never start (a job they depend on failed):" >&2
      echo "$queue" >&2
      return 1
    fi
    if (( SECONDS >= deadline )); then
      echo "slurm_cluster: jobs still queued after ${seconds} s:" >&2
      echo "$queue" >&2
      return 1
    fi
    sleep 1
  done
}

# slurm_cluster_jobs: one line per finished job (array tasks as <array job>_<task>), from the
# completion records: "<id> <name> <state> <exit code> <start> <end>" (times as Slurm writes
# them, e.g. 2026-01-31T12:00:00), in finishing order.
slurm_cluster_jobs() {
  [ -f "$SLURM_CLUSTER_DIR/log/jobcomp.txt" ] || return 0
  awk '{
    for (i = 1; i <= NF; ++i) { split($i, kv, "="); f[kv[1]] = substr($i, length(kv[1]) + 2) }
    id = f["JobId"]
    if (f["ArrayJobId"] != "" && f["ArrayJobId"] != "0" && f["ArrayTaskId"] != "4294967294")
      id = f["ArrayJobId"] "_" f["ArrayTaskId"]
    print id, f["Name"], f["JobState"], f["ExitCode"], f["StartTime"], f["EndTime"]
    delete f
  }' "$SLURM_CLUSTER_DIR/log/jobcomp.txt"
}

# _slurm_cluster_kill PIDFILE: ends the daemon whose pid the file holds (TERM, then KILL).
_slurm_cluster_kill() {
  local pid
  pid=$(cat "$1" 2>/dev/null) || return 0
  [ -n "$pid" ] || return 0
  kill "$pid" 2>/dev/null || return 0
  local i
  for i in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2>/dev/null
}

# slurm_cluster_stop: cancels every job of the cluster, stops slurmd, slurmctld and munged.
# Idempotent; safe to call from a trap before or after a failed start.
slurm_cluster_stop() {
  local dir=${SLURM_CLUSTER_DIR:-}
  [ -n "$dir" ] || return 0
  if [ -f "$dir/run/slurmctld.pid" ]; then
    scancel --quiet --full --user "$(id -un)" 2>/dev/null
    # Running job steps get KillWait (5 s) to end after SIGTERM.
    local i
    for i in $(seq 100); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.1
    done
  fi
  _slurm_cluster_kill "$dir/run/slurmd.pid"
  _slurm_cluster_kill "$dir/run/slurmctld.pid"
  _slurm_cluster_kill "$dir/munge/munged.pid"
  unset SLURM_CLUSTER_DIR SLURM_CONF
}

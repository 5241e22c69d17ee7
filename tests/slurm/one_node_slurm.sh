# A one-node Slurm on localhost for the tests (sourced, bash): munged, slurmctld and slurmd of Debian's
# slurm-wlm 22.05 and munge, every file under one temporary folder, free ports, no accounting (the harness
# polls squeue), stopped by stop_one_node_slurm (call it from a trap). Needs root (slurmd starts the tasks).
#
#   slurm_skip_reason        prints why the test cannot run here (nothing when it can)
#   start_one_node_slurm DIR starts the daemons with their files in DIR; exports SLURM_CONF
#   stop_one_node_slurm      stops what start_one_node_slurm started (by pid file), waits for them to end

slurm_skip_reason() {
  local p
  for p in munged slurmctld slurmd sbatch squeue sinfo; do
    command -v "$p" > /dev/null 2>&1 || { echo "$p not found (apt-get install slurm-wlm munge)"; return; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "not root: slurmd must run as root to start the tasks"; return; }
  local v
  v=$(slurmd -V 2> /dev/null | awk '{print $2}')
  case "$v" in
    22.05.*) ;;
    *) echo "slurmd -V gives '$v', the test is written for Debian 12's Slurm 22.05" ;;
  esac
}

# A TCP port nobody listens on (tried by connecting to it), in 20000-59999.
free_port() {
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 40000))
    if ! (exec 3<> "/dev/tcp/127.0.0.1/$p") 2> /dev/null; then
      echo "$p"
      return
    fi
  done
  echo "no free port found" >&2
  return 1
}

slurm_dir=""

start_one_node_slurm() {
  slurm_dir=$1
  mkdir -p "$slurm_dir/munge" "$slurm_dir/state" "$slurm_dir/spool"
  chmod 700 "$slurm_dir/munge"
  dd if=/dev/urandom of="$slurm_dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$slurm_dir/munge/munge.key"
  munged --force --socket="$slurm_dir/munge/socket" --key-file="$slurm_dir/munge/munge.key" \
    --log-file="$slurm_dir/munge/munged.log" --pid-file="$slurm_dir/munge/munged.pid" \
    --seed-file="$slurm_dir/munge/munged.seed"
  local host cpus ctl_port node_port
  host=$(hostname -s)
  cpus=$(nproc)
  [ "$cpus" -gt 2 ] && cpus=2
  ctl_port=$(free_port)
  node_port=$(free_port)
  while [ "$node_port" = "$ctl_port" ]; do node_port=$(free_port); done
  cat > "$slurm_dir/slurm.conf" << EOF
# One node on localhost for wetdem's tests (tests/slurm/one_node_slurm.sh); no accounting.
ClusterName=wetdemtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$slurm_dir/munge/socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/slurmctld.log
SlurmdLogFile=$slurm_dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
SchedulerParameters=sched_interval=1
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=100 State=UNKNOWN
PartitionName=wetdemtest Nodes=$host Default=YES MaxTime=60 State=UP
EOF
  export SLURM_CONF=$slurm_dir/slurm.conf
  slurmctld -c
  slurmd
  local state=""
  for _ in $(seq 1 60); do
    state=$(sinfo --noheader --format=%T 2> /dev/null || true)
    [ "$state" = idle ] && return 0
    sleep 0.5
  done
  echo "one-node Slurm did not come up (node state '$state'); logs in $slurm_dir:" >&2
  tail -n 20 "$slurm_dir/slurmctld.log" "$slurm_dir/slurmd.log" >&2 || true
  return 1
}

stop_one_node_slurm() {
  [ -n "$slurm_dir" ] || return 0
  local f pid
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    [ -f "$slurm_dir/$f" ] || continue
    pid=$(cat "$slurm_dir/$f")
    kill "$pid" 2> /dev/null || continue
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2> /dev/null || true
  done
  slurm_dir=""
}

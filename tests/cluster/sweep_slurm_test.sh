#!/usr/bin/env bash
# cluster/sweep.sbatch on a real one-node Slurm against the same sweep run unsharded.
# It starts munged (a key of its own) and slurmctld and slurmd (proctrack/linuxproc,
# task/none) on free ports, every state, spool, log and pid file in a temporary folder;
# submits the sweep as a 4-task job array; waits for the array to end; merges; stops the
# daemons by their pid files; and checks the merged sweep.csv and every series' files are
# byte-identical to the unsharded sweep's. Daemons that do not come up fail the test,
# saying which and showing its log.
#   sweep_slurm_test.sh MITPAR_SIM REPO_ROOT
set -euo pipefail
sim=$1 root=$2
source "$root/tests/cluster/small_sweep.sh"
for tool in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$tool" > /dev/null ||
    fail "$tool is not installed (toolchain/setup installs slurm-wlm and munge)"
done

work=$(mktemp -d)
chmod 755 "$work"  # munged wants its socket's folder open to all
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/log" "$work/run"
chmod 700 "$work/munge"
chmod 755 "$work/run"

stop_daemon() {  # stop_daemon PIDFILE: TERM, then wait (bounded) until it has gone
  local pid
  pid=$(cat "$1" 2> /dev/null) || return 0
  kill "$pid" 2> /dev/null || return 0
  wait_until 20 "$(basename "$1" .pid) to stop" \
    bash -c "! kill -0 $pid 2> /dev/null || grep -q '^[^ ]* ([^)]*) Z' /proc/$pid/stat" ||
    kill -KILL "$pid" 2> /dev/null || true
}
cleanup() {
  if [ -n "${job:-}" ]; then scancel "$job" 2> /dev/null || true; fi
  stop_daemon "$work/run/slurmd.pid"
  stop_daemon "$work/run/slurmctld.pid"
  stop_daemon "$work/run/munged.pid"
  rm -rf "$work"
}
trap cleanup EXIT

show_log_and_fail() {  # show_log_and_fail LOG MESSAGE
  echo "---- $1" >&2
  tail -n 30 "$1" >&2 2> /dev/null || echo "(no log)" >&2
  fail "$2"
}

port_is_free() { ! (: < "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
free_port() {
  local port
  for _ in $(seq 200); do
    port=$((20000 + RANDOM % 40000))
    if port_is_free "$port" && port_is_free $((port + 1)); then
      echo "$port"
      return 0
    fi
  done
  fail "no two free TCP ports for slurmctld and slurmd"
}

# munged, with a key of its own.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket=$work/run/munge.socket
munged --socket="$socket" --key-file="$work/munge/munge.key" --pid-file="$work/run/munged.pid" \
  --log-file="$work/log/munged.log" --seed-file="$work/munge/munged.seed" ||
  show_log_and_fail "$work/log/munged.log" "munged did not start"
munge --socket="$socket" --no-input | unmunge --socket="$socket" > /dev/null ||
  show_log_and_fail "$work/log/munged.log" "munged does not answer on $socket"

# slurmctld and slurmd: one node of 4 CPUs whatever this machine has (config_overrides), so
# the 4 tasks start at once; batch jobs scheduled without delay.
port=$(free_port)
node=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" << CONF
ClusterName=mitpar-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
SchedulerParameters=batch_sched_delay=0
SlurmdParameters=config_overrides
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
NodeName=$node NodeAddr=127.0.0.1 CPUs=4 State=UNKNOWN
PartitionName=mitpar Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" || show_log_and_fail "$work/log/slurmctld.log" "slurmctld did not start"
wait_until 30 "slurmctld answering on port $port" scontrol ping ||
  show_log_and_fail "$work/log/slurmctld.log" "slurmctld did not come up"
slurmd -f "$SLURM_CONF" || show_log_and_fail "$work/log/slurmd.log" "slurmd did not start"
node_idle() { [ "$(sinfo -h -n "$node" -o %t)" = idle ]; }
wait_until 30 "slurmd registering node $node as idle" node_idle ||
  show_log_and_fail "$work/log/slurmd.log" "slurmd did not come up"
echo "one-node Slurm up: slurmctld on port $port, node $node"

# The sweep as a job array of 4 shards.
# (The environment goes with the job as it is: an --export list would make slurmd ask for
# the user's login environment, seconds per task.)
job=$(MITPAR_SIM=$sim sbatch --parsable --array=1-4 --chdir="$work" \
        --output="$work/log/task-%A_%a.log" "$root/cluster/sweep.sbatch" "${small_sweep[@]}" \
        --out "$work/slurm") || fail "sbatch refused the job array"
reference_sweep "$work/reference" &  # meanwhile, on the side
reference=$!
array_ended() { [ -z "$(squeue -h -j "$job" 2> /dev/null)" ]; }
wait_until 120 "job array $job to end" array_ended ||
  show_log_and_fail "$work/log/slurmctld.log" "the job array did not finish"
states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c | xargs)
[ "$states" = "4 JobState=COMPLETED" ] ||
  { cat "$work"/log/task-*.log >&2; fail "the array's tasks ended as: $states"; }
echo "job array $job: $states"
"$sim" merge --no-plots "$work/slurm" > /dev/null || fail "merge of the Slurm sweep failed"

wait "$reference" || fail "the unsharded reference sweep failed"
compare_with_reference "$work/slurm" "$work/reference"

#!/bin/bash
# A private one-node Slurm cluster for the tests: its own munge daemon and
# key, slurmctld and slurmd on ports of their own, every file under DIR.
# Nothing of the machine's own Slurm or munge is used or changed.
#
#   source test/scripts/slurm_one_node.sh; slurm_start DIR; ...; slurm_stop
# slurm_start exports SLURM_CONF and waits until the node takes jobs.
set -u

slurm_start() {
  local dir=$1 node cpus memory
  mkdir -p "$dir"/{state,spool,log,munge}
  chmod 700 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --socket="$dir/munge/socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed" ||
    { echo "slurm_one_node: munged did not start" >&2; return 1; }
  node=$(hostname -s)
  cpus=$(nproc)
  memory=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2))
  cat > "$dir/slurm.conf" <<CONF
ClusterName=gic_test
SlurmctldHost=$node
SlurmctldPort=$((17000 + RANDOM % 2000))
SlurmdPort=$((19000 + RANDOM % 2000))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$node CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  SLURM_ONE_NODE_DIR=$dir
  slurmctld -i || { echo "slurm_one_node: slurmctld did not start" >&2; cat "$dir/log/slurmctld.log" >&2; return 1; }
  slurmd || { echo "slurm_one_node: slurmd did not start" >&2; cat "$dir/log/slurmd.log" >&2; return 1; }
  for _ in $(seq 60); do
    if sinfo -h -o '%t' 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then return 0; fi
    sleep 1
  done
  echo "slurm_one_node: the node never became idle: $(sinfo -h 2>&1)" >&2
  tail -20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2
  return 1
}

slurm_stop() {
  local dir=${SLURM_ONE_NODE_DIR:-}
  [ -n "$dir" ] || return 0
  for pid_file in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    [ -f "$pid_file" ] && kill "$(cat "$pid_file")" 2>/dev/null
  done
  return 0
}

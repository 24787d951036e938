#!/usr/bin/env bash
# Starts a single-node Slurm (munged, slurmctld and slurmd on localhost), submits the README's job array
# for a study spec, merges the parts and checks that results.json is byte-identical to one unsharded run.
# Needs root and Debian's slurm-wlm; run by .ci/run when both are there. Usage: job-array.sh GEARLAB SPEC SHARDS
# Exit 0: merged results byte-identical; 1: they differ or the merge failed (a gearlab bug); 3: Slurm itself
# could not be brought up or run the jobs here (an environment problem, reported as such).
set -euo pipefail
gearlab=$(realpath "$1"); spec=$(realpath "$2"); shards=${3:-8}
work=$(mktemp -d /tmp/gearlab-slurm.XXXXXX)
host=$(hostname -s)
cpus=$(nproc)
cleanup() {
    [ -f "$work/slurmd.pid" ] && kill "$(cat "$work/slurmd.pid")" 2>/dev/null || true
    [ -f "$work/slurmctld.pid" ] && kill "$(cat "$work/slurmctld.pid")" 2>/dev/null || true
    [ -f "$work/munged.pid" ] && kill "$(cat "$work/munged.pid")" 2>/dev/null || true
}
trap cleanup EXIT
mkdir -p "$work"/{munge,spool/ctld,spool/d,log,parts}
chmod 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/socket" --pid-file="$work/munged.pid" \
    --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" --force
cat > "$work/slurm.conf" <<CONF
ClusterName=gearlab-ci
SlurmctldHost=$host
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/spool/ctld
SlurmdSpoolDir=$work/spool/d
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldPort=46817
SlurmdPort=46818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
env_fail() { echo "Slurm environment problem: $*"; tail -20 "$work"/log/*.log 2>/dev/null || true; exit 3; }
slurmctld -f "$SLURM_CONF" || env_fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || env_fail "slurmd did not start"
ready=false
for _ in $(seq 60); do
    sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed)' && { ready=true; break; }
    sleep 1
done
$ready || env_fail "the node did not become idle within 60 s"
sinfo
cat > "$work/study.sbatch" <<JOB
#!/bin/bash
#SBATCH --job-name=gearlab-study
#SBATCH --array=0-$((shards - 1))
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/log/shard-%a.out
$gearlab run $spec --shard \$SLURM_ARRAY_TASK_ID/$shards --out $work/parts -q
JOB
job=$(sbatch --parsable --chdir="$work" "$work/study.sbatch") || env_fail "sbatch refused the job array"
echo "submitted job array $job ($shards tasks)"
for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
    sleep 1
done
states=$(sacct -n -j "$job" -o State 2>/dev/null | sort | uniq -c || true)
echo "$states"
count=$(ls "$work"/parts/part-*-of-"$shards".json 2>/dev/null | wc -l)
[ "$count" -eq "$shards" ] || env_fail "only $count of $shards shards wrote their part (see the shard logs)"
"$gearlab" merge "$work/merged" --spec "$spec" "$work"/parts/part-*-of-"$shards".json -q
"$gearlab" run "$spec" --out "$work/whole" -q
cmp "$work/whole/results.json" "$work/merged/results.json"
echo "slurm job array of $shards shards merged: results.json byte-identical to the unsharded run"
cleanup; trap - EXIT; sleep 1; rm -rf "$work"

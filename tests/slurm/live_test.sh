#!/usr/bin/env bash
# Live Slurm test (docs/cluster.md): a real single-node Slurm on loopback (munged, slurmctld,
# slurmd from Debian's slurm-wlm, config and key in a temporary folder) runs the script
# `battswarm slurm` writes as a 4-task job array; the merged shards must equal the same batch
# run locally, byte for byte. Then two tasks fail on purpose (one's runs fail, one is killed),
# `battswarm merge` must name exactly those shards, and its resubmit commands, run as printed,
# must complete the merge. Every daemon is stopped by the PID recorded at its start, on failure too.
# Usage: live_test.sh BATTSWARM_BINARY. Exit 0 pass, 1 fail, 77 skip (ctest SKIP_RETURN_CODE).
# No `cmd | head` or `cmd | grep -q` below: with pipefail, cmd's SIGPIPE would fail the test.
# Polled commands that may fail end in `|| true`: the ERR trap reaches into $(...) too.
set -eEuo pipefail

BIN=$(realpath "${1:?usage: live_test.sh BATTSWARM_BINARY}")
WAIT_S=${BATTSWARM_SLURM_WAIT_S:-120}  # s, the longest wait for one job or daemon
# BATTSWARM_SLURM_KEEP=1 keeps the temporary folder (config, logs, shards) for a look afterwards

skip() { echo "SKIP: $*"; exit 77; }
for tool in munged mungekey slurmctld slurmd sbatch scontrol scancel; do
  command -v "$tool" > /dev/null ||
    skip "$tool not found: install Slurm with scripts/install-deps.sh slurm (Debian's slurm-wlm and munge)"
done
# slurmd starts jobs as their submitter, which needs SlurmdUser=root
[ "$(id -u)" -eq 0 ] || skip "needs root: slurmd runs as root (SlurmdUser=root) to start jobs"

T=$(mktemp -d /tmp/battswarm-slurm-XXXXXX)
declare -A PID=()  # daemon name -> the PID recorded at its start
STEP="setting up"
SECONDS=0

log() { printf '[%3ds] %s\n' "$SECONDS" "$*"; }
fail() {
  echo "FAIL ($STEP): $*" >&2
  exit 1
}

# waits for a condition (a command) at most WAIT_S seconds
wait_for() {
  local what=$1 deadline=$((SECONDS + WAIT_S))
  shift
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || fail "timed out after ${WAIT_S}s waiting for $what"
    sleep 0.2
  done
}

stop_daemon() {
  local name=$1 pid=${PID[$1]:-}
  [ -n "$pid" ] || return 0
  kill -TERM "$pid" 2> /dev/null || true
  # a daemon that ignores TERM for 10 s is killed; wait reaps it, so no zombie stays behind
  for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.2; done
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
  unset "PID[$name]"
}

cleanup() {
  local code=$?
  trap - EXIT INT TERM ERR
  set +e
  if [ -n "${PID[slurmctld]:-}" ]; then
    # jobs first, so no slurmstepd or worker outlives its daemons
    scancel --quiet --full $(squeue -h -o %A 2> /dev/null | sort -u) 2> /dev/null
    for _ in $(seq 50); do [ -z "$(squeue -h -t RUNNING,COMPLETING 2> /dev/null)" ] && break; sleep 0.2; done
  fi
  stop_daemon slurmd
  stop_daemon slurmctld
  stop_daemon munged
  # anything still running from the temporary folder (a job step cut off by the daemons' end)
  for p in /proc/[0-9]*; do
    grep -qaF "$T" "$p/cmdline" 2> /dev/null && kill -KILL "${p#/proc/}" 2> /dev/null
  done
  if [ "$code" -ne 0 ] && [ "$code" -ne 77 ]; then
    for f in slurmctld.log slurmd.log munged.log; do
      [ -f "$T/$f" ] && { echo "--- last lines of $f ---"; tail -n 15 "$T/$f"; }
    done
    for f in "$T"/*/slurm-*.out; do [ -f "$f" ] && { echo "--- $f ---"; tail -n 10 "$f"; }; done
  fi
  if [ -n "${BATTSWARM_SLURM_KEEP:-}" ]; then echo "kept $T"; else rm -rf "$T"; fi
  exit "$code"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
trap 'fail "line $LINENO: \"$BASH_COMMAND\" failed"' ERR

# two free TCP ports, so several of these clusters can run on one machine
used_ports() {
  local f _sl local_addr _rest
  for f in /proc/net/tcp /proc/net/tcp6; do
    [ -r "$f" ] || continue
    while read -r _sl local_addr _rest; do echo $((16#${local_addr##*:})); done < <(tail -n +2 "$f")
  done
}
free_port() {
  local used p
  used=$(used_ports | sort -u)
  for _ in $(seq 500); do
    p=$((20000 + RANDOM % 30000))
    grep -qx "$p" <<< "$used" || grep -qx "$p" <<< "${2:-}" || { echo "$p"; return; }
  done
  fail "no free TCP port found"
}
CTLD_PORT=$(free_port)
SLURMD_PORT=$(free_port x "$CTLD_PORT")
NODE=battswarm-live
CPUS=$(nproc)

STEP="starting munged"
mkdir -p "$T/munge" "$T/state" "$T/spool"
# munged wants its socket's folders executable by all (any user may connect), the key private
chmod 0755 "$T" "$T/munge"
mungekey --create --keyfile="$T/munge/munge.key" 2> "$T/mungekey.log" || fail "mungekey: $(cat "$T/mungekey.log")"
chmod 0400 "$T/munge/munge.key"  # munged refuses a key others can read
munged --foreground --socket="$T/munge/munge.socket" --key-file="$T/munge/munge.key" \
  --log-file="$T/munged.log" --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/munged.seed" \
  > "$T/munged.stdout" 2>&1 &
PID[munged]=$!
munge_up() {
  kill -0 "${PID[munged]}" 2> /dev/null ||
    fail "munged exited: $(grep -h -i -m 3 'error\|fatal' "$T/munged.log" "$T/munged.stdout" 2> /dev/null)"
  [ -S "$T/munge/munge.socket" ]
}
wait_for "munged's socket" munge_up

STEP="starting slurmctld"
export SLURM_CONF="$T/slurm.conf"
cat > "$SLURM_CONF" << EOF
# a single-node cluster on loopback that needs no cgroups, systemd or accounting
ClusterName=battswarm-live
SlurmctldHost=localhost
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MailProg=/bin/true
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=live Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -f "$SLURM_CONF" > "$T/slurmctld.stdout" 2>&1 &
PID[slurmctld]=$!
ctld_up() {
  kill -0 "${PID[slurmctld]}" 2> /dev/null ||
    fail "slurmctld exited: $(grep -h -i -m 3 'error\|fatal' "$T/slurmctld.log" "$T/slurmctld.stdout" 2> /dev/null)"
  grep -q "is UP" <<< "$(scontrol ping 2> /dev/null || true)"
}
wait_for "slurmctld to answer" ctld_up

STEP="starting slurmd"
slurmd -D -N "$NODE" -f "$SLURM_CONF" > "$T/slurmd.stdout" 2>&1 &
PID[slurmd]=$!
node_idle() {
  kill -0 "${PID[slurmd]}" 2> /dev/null ||
    fail "slurmd exited: $(grep -h -i -m 3 'error\|fatal' "$T/slurmd.log" "$T/slurmd.stdout" 2> /dev/null)"
  grep -q "State=IDLE " <<< "$(scontrol show node "$NODE" -o 2> /dev/null || true)"
}
wait_for "node $NODE to be idle" node_idle
log "cluster up: munged ${PID[munged]}, slurmctld ${PID[slurmctld]} (port $CTLD_PORT), slurmd ${PID[slurmd]} (port $SLURMD_PORT), $CPUS CPUs"

# the batch: 12 short runs (a few seconds of CPU in all), 3 per array task, under a folder whose
# name a shell would split and run: the script must carry it quoted, and run nothing of it
STEP="running the batch locally"
BATCH="$T/my batch 'q' \$(touch PWNED);x"
mkdir -p "$BATCH" "$T/elsewhere"
printf 'swarm: {size: 4}\nstop: {time_limit_s: 60}\n' > "$BATCH/base.yaml"
printf 'name: live\nbase: base.yaml\nsweep:\n  method: [null, baseline]\n  swarm.size: [2, 6]\nseeds: 3\n' > "$BATCH/live.yaml"
"$BIN" batch "$BATCH/live.yaml" -j 2 -o "$T/local" 2> "$T/local.log" || fail "$(tail -n 5 "$T/local.log")"
[ "$(grep -c ',ok,' "$T/local/runs.csv")" -eq 12 ] || fail "expected 12 ok runs in $T/local/runs.csv"

# the first printed line that starts with $2, without that prefix
printed() { sed -n "/^$2/{s/^$2 *//p;q}" <<< "$1"; }

# JobState of every task of array job $1, one "TASK STATE" line each (scontrol keeps ended jobs for MinJobAge, 300 s)
task_states() {
  { scontrol show job "$1" -o 2> /dev/null || true; } |
    sed -n 's/.*ArrayTaskId=\([^ ]*\).*JobState=\([^ ]*\).*/\1 \2/p' | sort -n
}
job_ended() {
  local states
  states=$(task_states "$1")
  [ -n "$states" ] && ! grep -qvE ' (COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)$' <<< "$states"
}
# runs a printed sbatch command (a string of shell words) from another folder; echoes the job id
submit() {
  local out
  out=$(cd "$T/elsewhere" && eval "$1") || fail "'$1' failed: $out"
  sed -n 's/^Submitted batch job \([0-9]*\)$/\1/p' <<< "$out"
}

# the merged folder must hold the local batch's bytes (provenance.json and jobs.log aside: times, host)
same_as_local() {
  local f
  for f in runs.csv manifest.csv batch.yaml; do
    cmp "$T/local/$f" "$1/$f" || fail "$1/$f differs from the local batch's"
  done
  diff -r --exclude=provenance.json "$T/local/runs" "$1/runs" > "$T/diff.txt" || fail "runs differ: $(head -n 5 "$T/diff.txt")"
  diff -r "$T/local/configs" "$1/configs" > "$T/diff.txt" || fail "configs differ: $(head -n 5 "$T/diff.txt")"
}

STEP="asking for what the cluster cannot give"
# the cluster's own limits, read from it: MaxArraySize (1001 by default) and the node's CPUs
code=0
(cd "$BATCH" && "$BIN" slurm live.yaml --array 2000 -o ../toolarge) 2> "$T/refused.txt" || code=$?
[ "$code" -eq 2 ] && grep -q "above this cluster's MaxArraySize 1001" "$T/refused.txt" ||
  fail "--array 2000 was not refused for MaxArraySize (exit $code): $(cat "$T/refused.txt")"
code=0
(cd "$BATCH" && "$BIN" slurm live.yaml --array 4 -j $((CPUS + 1)) -o ../toowide) 2> "$T/refused.txt" || code=$?
[ "$code" -eq 2 ] && grep -q "no node of this cluster has more than $CPUS CPUs" "$T/refused.txt" ||
  fail "-j $((CPUS + 1)) was not refused on a $CPUS-CPU node (exit $code): $(cat "$T/refused.txt")"
[ ! -e "$T/toolarge" ] && [ ! -e "$T/toowide" ] || fail "a refused slurm wrote its folder"

STEP="submitting the array and its merge job"
(cd "$BATCH" && "$BIN" slurm live.yaml --array 4 -j 1 -o ../cluster) > "$T/slurm.txt" || fail "battswarm slurm failed"
SLURM_TXT=$(cat "$T/slurm.txt")
SCRIPT="$T/cluster/slurm.sbatch"
grep -q "^#SBATCH --cpus-per-task=1$" "$SCRIPT" || fail "no --cpus-per-task=1 in $SCRIPT"
LIMIT=$(sed -n 's/^#SBATCH --time=//p' "$SCRIPT")
[ -n "$LIMIT" ] || fail "no --time in $SCRIPT"
# the printed line submits the array, then merge.sbatch with --dependency=afterany on it
SUBMIT_OUT=$(cd "$T/elsewhere" && eval "$(printed "$SLURM_TXT" submit:)" && echo "array job ${jid%%;*}") ||
  fail "'$(printed "$SLURM_TXT" submit:)' failed: $SUBMIT_OUT"
JOB=$(sed -n 's/^array job \([0-9]*\)$/\1/p' <<< "$SUBMIT_OUT")
MERGE_JOB=$(sed -n 's/^Submitted batch job \([0-9]*\)$/\1/p' <<< "$SUBMIT_OUT")
[ -n "$JOB" ] && [ -n "$MERGE_JOB" ] || fail "no job ids from the submit line: $SUBMIT_OUT"
grep -q "Dependency=afterany:${JOB}_\*" <<< "$(scontrol show job "$MERGE_JOB" -o)" ||
  fail "merge job $MERGE_JOB does not wait for array $JOB: $(scontrol show job "$MERGE_JOB" -o)"
wait_for "job $JOB to end" job_ended "$JOB"
STATES=$(task_states "$JOB")
log "job $JOB ended: $(tr '\n' ' ' <<< "$STATES")"
[ "$STATES" = "$(printf '%s COMPLETED\n' 0 1 2 3)" ] || fail "expected tasks 0-3 COMPLETED, got: $STATES"
# Slurm took the script's limit and CPU count
IFS=: read -r h m s <<< "$LIMIT"
JOB_INFO=$(scontrol show job "$JOB" -o | sed -n 1p)
grep -q "TimeLimit=$(printf '%02d:%02d:%02d' "$h" "$((10#$m))" "$((10#$s))") " <<< "$JOB_INFO" ||
  fail "job's TimeLimit is not the script's $LIMIT: $JOB_INFO"
grep -q "NumCPUs=1 " <<< "$JOB_INFO" || fail "a task did not get 1 CPU: $JOB_INFO"
merge_job_ended() { grep -qE "JobState=(COMPLETED|FAILED|CANCELLED|TIMEOUT)" <<< "$(scontrol show job "$MERGE_JOB" -o 2> /dev/null || true)"; }
wait_for "merge job $MERGE_JOB to end" merge_job_ended
grep -q "JobState=COMPLETED" <<< "$(scontrol show job "$MERGE_JOB" -o)" ||
  fail "merge job failed: $(cat "$T"/cluster/slurm-merge-*.out)"
[ -f "$T/cluster/report.md" ] && [ -d "$T/cluster/figures" ] || fail "the merge job wrote no report or figures"
same_as_local "$T/cluster"
FIRST_RUN=$(sed -n '2{s/^"//;s/",.*//;p}' "$T/local/manifest.csv")
grep -q "\"array_job_id\": \"$JOB\"" "$T/cluster/runs/$FIRST_RUN/provenance.json" ||
  fail "run $FIRST_RUN's provenance names no array job $JOB"
log "merge job $MERGE_JOB merged, plotted and reported after the array; runs record their job ids"

STEP="merging the array's shards"
MERGE=$(printed "$SLURM_TXT" then:)
(cd "$T/elsewhere" && eval "${MERGE/#battswarm/\"\$BIN\"}") 2> "$T/merge.txt" || fail "merge failed: $(cat "$T/merge.txt")"
same_as_local "$T/cluster"
log "merged shards equal the local batch (runs.csv, manifest, configs, 12 run folders)"

STEP="failing two tasks on purpose"
cat > "$T/fail.sh" << EOF
#!/bin/sh
# a worker wrapper (BATTSWARM_WORKER): task 1's runs fail, task 3's batch is killed outright
case "\${SLURM_ARRAY_TASK_ID:-}" in
  1) echo "task 1 fails on purpose" >&2; exit 3 ;;
  3) kill -KILL "\$PPID"; exit 9 ;;
esac
exec "$BIN" "\$@"
EOF
chmod +x "$T/fail.sh"
(cd "$BATCH" && "$BIN" slurm live.yaml --array 4 -j 1 --no-merge-job -o ../recover) > "$T/slurm.txt" || fail "battswarm slurm failed"
SLURM_TXT=$(cat "$T/slurm.txt")
JOB=$(BATTSWARM_WORKER="$T/fail.sh" submit "$(printed "$SLURM_TXT" submit:)")
wait_for "job $JOB to end" job_ended "$JOB"
STATES=$(task_states "$JOB")
log "job $JOB ended: $(tr '\n' ' ' <<< "$STATES")"
[ "$STATES" = "$(printf '0 COMPLETED\n1 FAILED\n2 COMPLETED\n3 FAILED')" ] ||
  fail "expected tasks 1 and 3 FAILED, 0 and 2 COMPLETED, got: $STATES"

STEP="merging with two shards unfinished"
MERGE=$(printed "$SLURM_TXT" then:)
MERGE=${MERGE/#battswarm/\"\$BIN\"}
code=0
(cd "$T/elsewhere" && eval "$MERGE") 2> "$T/merge.txt" || code=$?
REPORT=$(cat "$T/merge.txt")
[ "$code" -eq 1 ] || fail "merge with unfinished shards exited $code, expected 1: $REPORT"
grep -q "^shard 1: incomplete: 3 failed, 0 not finished of 3 runs" <<< "$REPORT" || fail "shard 1 not reported: $REPORT"
grep -q "^shard 3: incomplete: 0 failed, 3 not finished of 3 runs" <<< "$REPORT" || fail "shard 3 not reported: $REPORT"
[ "$(grep -c '^shard ' <<< "$REPORT")" -eq 2 ] || fail "expected only shards 1 and 3 reported: $REPORT"
mapfile -t RESUBMIT < <(sed -n 's/^  resubmit: //p' <<< "$REPORT")
[ "${#RESUBMIT[@]}" -eq 2 ] || fail "expected two resubmit commands: $REPORT"
[ "${RESUBMIT[0]}" = "$(printed "$SLURM_TXT" resubmit: | sed 's/=K /=1 /; s/   #.*//')" ] ||
  fail "merge's resubmit command '${RESUBMIT[0]}' is not the one battswarm slurm printed"
log "merge named shards 1 and 3: ${RESUBMIT[*]}"

STEP="resubmitting the failed tasks"
for cmd in "${RESUBMIT[@]}"; do
  JOB=$(submit "$cmd")
  wait_for "job $JOB to end" job_ended "$JOB"
  STATES=$(task_states "$JOB")
  [ "$(wc -l <<< "$STATES")" -eq 1 ] && [[ "$STATES" == *" COMPLETED" ]] || fail "'$cmd' gave: $STATES"
  log "'$cmd': job $JOB, task $STATES"
done
(cd "$T/elsewhere" && eval "$MERGE") 2> "$T/merge.txt" || fail "merge after resubmission failed: $(cat "$T/merge.txt")"
same_as_local "$T/recover"
log "after resubmission the merge equals the local batch"

STEP="stopping a task at its time limit"
# task 2 sleeps past its 2-minute limit: Slurm's warning 30 s before it (--signal=B:USR1@30; Slurm
# may send it up to a minute early) stops its batch cleanly, and merge, seeing the batch's
# "stopped by SIGUSR1", gives its resubmit line twice the limit
printf '#!/bin/sh\n[ "${SLURM_ARRAY_TASK_ID:-}" = 2 ] && sleep 600\nexec "%s" "$@"\n' "$BIN" > "$T/late.sh"
chmod +x "$T/late.sh"
(cd "$BATCH" && "$BIN" slurm live.yaml --array 4 -j 1 --time 2 --signal-grace 30 --no-merge-job -o ../late) > "$T/slurm.txt" ||
  fail "battswarm slurm failed"
SLURM_TXT=$(cat "$T/slurm.txt")
grep -q "^#SBATCH --signal=B:USR1@30$" "$T/late/slurm.sbatch" || fail "no --signal=B:USR1@30 in $T/late/slurm.sbatch"
JOB=$(BATTSWARM_WORKER="$T/late.sh" submit "$(printed "$SLURM_TXT" submit:)")
WAIT_S=$((WAIT_S + 180)) wait_for "job $JOB to end" job_ended "$JOB"  # up to its 2-minute limit
grep -q "stopped by SIGUSR1" "$T/late/slurm-${JOB}_2.out" || fail "task 2's batch did not stop on SIGUSR1: $(cat "$T/late/slurm-${JOB}_2.out")"
code=0
(cd "$T/elsewhere" && eval "$(printed "$SLURM_TXT" then:)") 2> "$T/merge.txt" || code=$?
REPORT=$(cat "$T/merge.txt")
[ "$code" -eq 1 ] || fail "merge with a timed-out shard exited $code, expected 1: $REPORT"
grep -q "^shard 2: stopped at its time limit" <<< "$REPORT" || fail "shard 2 not named as stopped at its limit: $REPORT"
grep -q "^  resubmit: sbatch --array=2 --time=0:04:00 " <<< "$REPORT" || fail "no resubmit line with twice the limit: $REPORT"
log "a task stopped by Slurm's warning before its limit: merge resubmits it with --time=0:04:00"

STEP="merging while tasks are still in the queue"
# every run sleeps first: two tasks run (2 CPUs), the others pend; merge must not advise
# resubmitting a running one, since a second copy would fight the first for its shard
printf '#!/bin/sh\nsleep 20\nexec "%s" "$@"\n' "$BIN" > "$T/slow.sh"
chmod +x "$T/slow.sh"
(cd "$BATCH" && "$BIN" slurm live.yaml --array 4 -j 1 --no-merge-job -o ../queued) > "$T/slurm.txt" || fail "battswarm slurm failed"
SLURM_TXT=$(cat "$T/slurm.txt")
JOB=$(BATTSWARM_WORKER="$T/slow.sh" submit "$(printed "$SLURM_TXT" submit:)")
running() { grep -q "JobState=RUNNING" <<< "$(scontrol show job "$JOB" -o 2> /dev/null || true)" && compgen -G "$T/queued/slurm-${JOB}_*.out" > /dev/null; }
wait_for "job $JOB to run" running
code=0
(cd "$T/elsewhere" && eval "$(printed "$SLURM_TXT" then:)") 2> "$T/merge.txt" || code=$?
REPORT=$(cat "$T/merge.txt")
[ "$code" -eq 1 ] || fail "merge during the job exited $code, expected 1: $REPORT"
grep -qE "^shard [0-3]: still in the queue: task ${JOB}_[0-3] is RUNNING" <<< "$REPORT" ||
  fail "merge did not see the running tasks in the queue: $REPORT"
for k in 0 1 2 3; do
  if grep -q "^shard $k: still in the queue: task ${JOB}_$k is RUNNING" <<< "$REPORT"; then
    ! grep -q "resubmit: sbatch --array=$k " <<< "$REPORT" || fail "merge advised resubmitting running task $k: $REPORT"
  fi
done
scancel --quiet "$JOB"
log "merge named the tasks still in the queue: $(grep -c 'still in the queue' <<< "$REPORT") of 4"

STEP="running inside one allocation"
# one job of two tasks instead of an array: the shards run as srun steps, then merge into the folder
ALLOC_OUT=$(cd "$T/elsewhere" && sbatch -n 2 -c 1 --output="$T/alloc.out" \
  --wrap "cd $(printf %q "$BATCH") && $(printf %q "$BIN") slurm live.yaml --inside-allocation -o ../alloc") ||
  fail "sbatch --wrap failed: $ALLOC_OUT"
ALLOC_JOB=$(sed -n 's/^Submitted batch job \([0-9]*\)$/\1/p' <<< "$ALLOC_OUT")
alloc_ended() { grep -qE "JobState=(COMPLETED|FAILED|CANCELLED|TIMEOUT)" <<< "$(scontrol show job "$ALLOC_JOB" -o 2> /dev/null || true)"; }
wait_for "allocation job $ALLOC_JOB to end" alloc_ended
grep -q "JobState=COMPLETED" <<< "$(scontrol show job "$ALLOC_JOB" -o)" || fail "allocation job failed: $(cat "$T/alloc.out")"
grep -q "12 runs in 2 srun steps of 1 CPU in job $ALLOC_JOB" "$T/alloc.out" || fail "no 2-step line: $(cat "$T/alloc.out")"
same_as_local "$T/alloc"
log "inside one allocation: 2 srun steps, merged equal to the local batch"

STEP="requeueing a running task"
# Slurm stops a requeued task with SIGTERM: its batch keeps what finished, and the task's second
# start resumes the shard; with --open-mode=append its log keeps both attempts
(cd "$BATCH" && "$BIN" slurm live.yaml --array 1 -j 1 --requeue --no-merge-job -o ../requeued) > "$T/slurm.txt" ||
  fail "battswarm slurm failed"
SLURM_TXT=$(cat "$T/slurm.txt")
grep -q "^#SBATCH --requeue$" "$T/requeued/slurm.sbatch" || fail "no --requeue in the script"
printf '#!/bin/sh\nsleep 2\nexec "%s" "$@"\n' "$BIN" > "$T/slow.sh"
JOB=$(BATTSWARM_WORKER="$T/slow.sh" submit "$(printed "$SLURM_TXT" submit:)")
first_run_done() { compgen -G "$T/requeued/shard-0/runs/*/summary.csv" > /dev/null; }
wait_for "a first run of job $JOB" first_run_done
scontrol requeue "$JOB" || fail "scontrol requeue $JOB failed"
# Slurm holds a requeued batch job back (Reason=BeginTime, over two minutes): released whenever it
# is seen held, since the hold is set only once the first attempt has ended (slower under ASan), and
# not within 3 s of the requeue: slurmd refuses a relaunch whose credential dates from the second
# it revoked the first one in ("Job credential revoked"), which ends the job FAILED
REQUEUED_AT=$SECONDS
requeued_done() {
  local state
  state=$(scontrol show job "$JOB" -o 2> /dev/null || true)
  if [ $((SECONDS - REQUEUED_AT)) -ge 3 ] && grep -q "JobState=PENDING" <<< "$state" &&
    grep -q "Reason=BeginTime" <<< "$state"; then
    scontrol update JobId="$JOB" StartTime=now > /dev/null 2>&1 || true
  fi
  grep -q "JobState=COMPLETED" <<< "$state"
}
wait_for "requeued job $JOB to complete" requeued_done
grep -q "Restarts=1" <<< "$(scontrol show job "$JOB" -o)" || fail "job $JOB was not restarted: $(scontrol show job "$JOB" -o)"
TASK_LOG=$(compgen -G "$T/requeued/slurm-${JOB}_0.out")
grep -q "stopped by SIGTERM" "$TASK_LOG" || fail "the first attempt's stop is not in the appended log: $(cat "$TASK_LOG")"
[ "$(grep -c ',ok,' "$T/requeued/shard-0/runs.csv")" -eq 12 ] || fail "the requeued shard did not finish its 12 runs"
grep -q '"restart_count": "1"' "$T"/requeued/shard-0/runs/*/provenance.json ||
  fail "no run records the restart (SLURM_RESTART_COUNT)"
log "requeued job $JOB: SIGTERM kept the finished runs, the restart resumed the shard, the log kept both"
[ -z "$(find "$T" -name PWNED)" ] || fail "a folder name ran as a command: $(find "$T" -name PWNED)"
STEP="stopping the cluster"

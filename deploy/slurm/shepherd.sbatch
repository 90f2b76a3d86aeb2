#!/usr/bin/env bash
# One Shepherd service as one Slurm heterogeneous job: component 0 runs the master, component 1
# runs the workers (one task per node, one simulator thread per CPU of the task).
#
# Submit it with deploy/slurm/submit.sh (which sets the sizes); by hand:
#   sbatch --ntasks=1 --cpus-per-task=1 : --nodes=4 --ntasks-per-node=1 --cpus-per-task=32 \
#          --export=ALL,SHEPHERD_JOB_FILE=$PWD/configs/jobs/quick.txtpb deploy/slurm/shepherd.sbatch
#
# Knobs (environment, all optional):
#   SHEPHERD_BIN_DIR       folder with shepherd, shepherd-master, shepherd-worker (default: PATH)
#   SHEPHERD_STATE_DIR     master state on shared storage (default: $SLURM_SUBMIT_DIR/shepherd-state);
#                          a requeued job resumes from it
#   SHEPHERD_PORT          master port for workers and clients (default 5555)
#   SHEPHERD_STATUS_PORT   status PUB port (default 5556)
#   SHEPHERD_MASTER_HOST   address workers use to reach the master (default: the first host of
#                          component 0 as Slurm names it)
#   SHEPHERD_JOB_FILE      a job file to run to the end; then the service stops. Without it the
#                          service stays up until the time limit and takes jobs from
#                          `submit.sh --to-running` (it writes its address to STATE_DIR/master.addr)
#   SHEPHERD_MASTER_ARGS / SHEPHERD_WORKER_ARGS   extra flags (e.g. CURVE keys, log level)
#   SHEPHERD_CURVE_MASTER_KEY / SHEPHERD_CURVE_KEY with CURVE: the key files the job's own
#                          client commands (submit, watch, result) use (docs/security.md)
#SBATCH --job-name=shepherd
#SBATCH --output=shepherd-%j.out
#SBATCH --requeue
set -euo pipefail

bin=${SHEPHERD_BIN_DIR:+$SHEPHERD_BIN_DIR/}
state_dir=${SHEPHERD_STATE_DIR:-${SLURM_SUBMIT_DIR:-$PWD}/shepherd-state}
port=${SHEPHERD_PORT:-5555}
status_port=${SHEPHERD_STATUS_PORT:-5556}
master_host=${SHEPHERD_MASTER_HOST:-$(scontrol show hostnames "${SLURM_JOB_NODELIST_HET_GROUP_0:-$SLURM_JOB_NODELIST}" | head -n 1)}
master_addr="tcp://$master_host:$port"
status_addr="tcp://$master_host:$status_port"
threads=${SLURM_CPUS_PER_TASK_HET_GROUP_1:-${SLURM_CPUS_PER_TASK:-1}}
log_dir="$state_dir/logs/${SLURM_JOB_ID:-local}"
mkdir -p "$state_dir" "$log_dir" "$state_dir/results"

log() { echo "$(date -u +%FT%TZ) shepherd.sbatch: $*"; }
log "job ${SLURM_JOB_ID:-?} (restart ${SLURM_RESTART_COUNT:-0}); master $master_addr; state $state_dir; logs $log_dir"

# The master binds every interface of its node; workers and clients use master_host.
srun --het-group=0 --ntasks=1 "${bin}shepherd-master" --listen "tcp://*:$port" --status "tcp://*:$status_port" \
  --state-dir "$state_dir" ${SHEPHERD_MASTER_ARGS:-} > "$log_dir/master.log" 2>&1 &
master_pid=$!

stop_all() {
  log "stopping"
  [[ -n "${workers_pid:-}" ]] && kill -TERM "$workers_pid" 2>/dev/null || true
  kill -TERM "$master_pid" 2>/dev/null || true
  wait 2>/dev/null || true
}
trap stop_all EXIT

# Wait for the master to answer (up to a minute: a requeued master first reloads its state).
up=0
for _ in $(seq 1 300); do
  if "${bin}shepherd" workers --master "$master_addr" --timeout-ms 1000 > /dev/null 2>&1; then up=1; break; fi
  kill -0 "$master_pid" 2>/dev/null || { log "master exited; see $log_dir/master.log"; exit 1; }
  sleep 0.2
done
[[ $up -eq 1 ]] || { log "master does not answer at $master_addr; see $log_dir/master.log"; exit 1; }
echo "$master_addr" > "$state_dir/master.addr"
echo "$status_addr" > "$state_dir/status.addr"
log "master is up"

srun --het-group=1 "${bin}shepherd-worker" --master "$master_addr" --threads "$threads" \
  ${SHEPHERD_WORKER_ARGS:-} > "$log_dir/workers.log" 2>&1 &
workers_pid=$!

if [[ -z "${SHEPHERD_JOB_FILE:-}" ]]; then
  log "serving until the time limit; submit with deploy/slurm/submit.sh --to-running $state_dir JOBFILE"
  wait "$master_pid"
  exit 0
fi

# One-shot mode. A requeued job finds the id of the job it submitted before and follows it
# (the master resumed it from the state directory) instead of submitting it again.
marker="$state_dir/submitted-$(basename "$SHEPHERD_JOB_FILE").id"
if [[ -s "$marker" ]]; then
  job_id=$(cat "$marker")
  log "following job $job_id submitted before the requeue"
else
  job_id=$("${bin}shepherd" submit "$SHEPHERD_JOB_FILE" --master "$master_addr")
  echo "$job_id" > "$marker"
  log "submitted $SHEPHERD_JOB_FILE as job $job_id"
fi
"${bin}shepherd" watch "$job_id" --master "$master_addr" > "$log_dir/watch.log" 2>&1 || true
"${bin}shepherd" result "$job_id" --master "$master_addr" --json > "$state_dir/results/$job_id.json"
cp "$state_dir/results/$job_id.json" "$state_dir/results/slurm-${SLURM_JOB_ID:-local}.json"
"${bin}shepherd" result "$job_id" --master "$master_addr"
log "result in $state_dir/results/$job_id.json"

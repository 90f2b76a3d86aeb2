#!/usr/bin/env bash
# The experiment recipe's workers (docs/deploy.md): one element of a job array a node, one
# shepherd-worker on all of the task's CPUs. It reads the master's address from
# $SHEPHERD_EXP_DIR/master.addr (waiting for it) and restarts the worker on the new address when
# the file changes (a requeued master on another node or port); while the master is away the
# worker reconnects by itself. Killed or requeued, the master hands its evaluations to the others.
# Environment: SHEPHERD_EXP_DIR (required), SHEPHERD_BIN_DIR, SHEPHERD_WORKER_ARGS (e.g. CURVE).
#SBATCH --job-name=shepherd-worker
#SBATCH --requeue
set -euo pipefail
source "${SHEPHERD_DEPLOY_DIR:?SHEPHERD_DEPLOY_DIR is not set}/common.sh"

threads=${SLURM_CPUS_PER_TASK:-1}
name=worker-${SLURM_ARRAY_TASK_ID:-0}
worker_pid=""
trap '[[ -n "$worker_pid" ]] && kill -TERM $worker_pid 2>/dev/null; wait; exit 0' TERM INT
while true; do
  addr=$(master_addr)
  if [[ -z "$addr" ]]; then sleep 2; continue; fi
  log "$name: worker with $threads threads on master $addr"
  srun --ntasks=1 --cpus-per-task="$threads" "${bin}shepherd-worker" --master "$addr" --threads "$threads" ${SHEPHERD_WORKER_ARGS:-} \
    >> "$(log_file "$name")" 2>&1 &
  worker_pid=$!
  while kill -0 "$worker_pid" 2>/dev/null; do
    sleep 2
    now=$(master_addr)
    if [[ -n "$now" && "$now" != "$addr" ]]; then
      log "$name: the master moved to $now"
      kill -TERM "$worker_pid" 2>/dev/null || true
      break
    fi
  done
  wait "$worker_pid" || log "$name: worker exited with status $?"
  worker_pid=""
  sleep 1
done

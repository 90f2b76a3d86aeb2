#!/usr/bin/env bash
# The experiment recipe's client (docs/deploy.md): `shepherd experiment EXPFILE --master ADDR
# --out $SHEPHERD_EXP_DIR/results --keep-jobs` until the experiment is complete. The folder makes
# it resumable: a requeued client skips the runs it holds and follows the design runs the master
# already has (it never submits one twice; --keep-jobs: a stop leaves them running). When the
# master is away (killed, requeued, moved) the command fails; this script waits for master.addr
# to name a master that answers and runs it again. Complete: it cancels the master's and the
# workers' jobs. 10 failures in a row, each within 60 s of its start: it gives up (exit 1).
# Environment: SHEPHERD_EXP_DIR, SHEPHERD_EXP_FILE (required), SHEPHERD_BIN_DIR,
# SHEPHERD_JOBS_AT_ONCE (8), SHEPHERD_CANCEL_JOBS (Slurm job ids to cancel at the end),
# SHEPHERD_CURVE_MASTER_KEY / SHEPHERD_CURVE_KEY (read by shepherd itself).
#SBATCH --job-name=shepherd-client
#SBATCH --requeue
set -uo pipefail
source "${SHEPHERD_DEPLOY_DIR:?SHEPHERD_DEPLOY_DIR is not set}/common.sh"
spec=${SHEPHERD_EXP_FILE:?SHEPHERD_EXP_FILE is not set}

client_pid=""
trap '[[ -n "$client_pid" ]] && kill -TERM $client_pid 2>/dev/null; wait; exit 3' TERM INT
failures=0
while true; do
  addr=$(wait_for_master)
  log "shepherd experiment $spec --master $addr (restart ${SLURM_RESTART_COUNT:-0})"
  started=$(date +%s)
  srun --ntasks=1 --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" "${bin}shepherd" experiment "$spec" --master "$addr" --out "$exp_dir/results" \
    --jobs-at-once "${SHEPHERD_JOBS_AT_ONCE:-8}" --keep-jobs --threads "${SLURM_CPUS_PER_TASK:-1}" \
    >> "$(log_file client)" 2>&1 &
  client_pid=$!
  wait "$client_pid"
  rc=$?
  client_pid=""
  if [[ $rc -eq 0 ]]; then
    log "experiment complete: $exp_dir/results"
    [[ -n "${SHEPHERD_CANCEL_JOBS:-}" ]] && scancel ${SHEPHERD_CANCEL_JOBS}
    exit 0
  fi
  if (( $(date +%s) - started < 60 )); then failures=$((failures + 1)); else failures=1; fi
  log "shepherd experiment exited with status $rc (failure $failures in a row); see $(log_file client)"
  (( failures >= 10 )) && { log "giving up"; exit 1; }
  sleep 3
done

#!/usr/bin/env bash
# The experiment recipe's master (docs/deploy.md): shepherd-master on this node with its state on
# shared storage; once it answers, its address goes to $SHEPHERD_EXP_DIR/master.addr, where the
# workers and the client read it. Requeued (killed, preempted, node lost), it resumes every job
# from its journal, possibly on another node: it removes master.addr at start and writes its new
# address when it is up. It runs until cancelled (the client's job cancels it at the end).
# Environment: SHEPHERD_EXP_DIR (required), SHEPHERD_BIN_DIR, SHEPHERD_PORT (5555; the status
# port is PORT+1), SHEPHERD_MASTER_HOST (the address others use; default: this node's name),
# SHEPHERD_MASTER_ARGS (e.g. the CURVE flags), SHEPHERD_MOVE_PORT=1 (tests: a requeued master
# listens on PORT + 2 x restarts, as if the requeue had moved it).
#SBATCH --job-name=shepherd-master
#SBATCH --requeue
set -euo pipefail
source "${SHEPHERD_DEPLOY_DIR:?SHEPHERD_DEPLOY_DIR is not set}/common.sh"

port=${SHEPHERD_PORT:-5555}
[[ "${SHEPHERD_MOVE_PORT:-0}" == 1 ]] && port=$((port + 2 * ${SLURM_RESTART_COUNT:-0}))
host=${SHEPHERD_MASTER_HOST:-$(hostname)}
addr="tcp://$host:$port"
rm -f "$addr_file"
master_pid=""
trap '[[ -n "$master_pid" ]] && kill -TERM $master_pid 2>/dev/null; wait; exit 0' TERM INT
# A master that exits before it answers is started again, every 10 s for 5 min: a requeued job
# can start before the lock of the killed master on the state directory is released (on NFS,
# a dead node's lock lasts until its lease ends).
for attempt in $(seq 1 30); do
  log "restart ${SLURM_RESTART_COUNT:-0}, attempt $attempt: master $addr, state $exp_dir/state"
  srun --ntasks=1 --cpus-per-task="${SLURM_CPUS_PER_TASK:-1}" "${bin}shepherd-master" \
    --listen "tcp://*:$port" --status "tcp://*:$((port + 1))" --state-dir "$exp_dir/state" \
    ${SHEPHERD_MASTER_ARGS:-} >> "$(log_file master)" 2>&1 &
  master_pid=$!
  # Until it answers (a requeued master first reads its journal: seconds per million results).
  while kill -0 "$master_pid" 2>/dev/null; do
    if "${bin}shepherd" workers --master "tcp://127.0.0.1:$port" --timeout-ms 1000 > /dev/null 2>&1; then
      echo "$addr" > "$addr_file.tmp" && mv "$addr_file.tmp" "$addr_file"
      log "master is up at $addr"
      wait "$master_pid"
      exit $?
    fi
    sleep 0.2
  done
  log "master exited before answering; see $(log_file master)"
  master_pid=""
  sleep 10
done
log "giving up"
exit 1

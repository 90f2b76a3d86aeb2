# Shared by the experiment recipe's batch scripts (sourced; docs/deploy.md): the shared
# folder's layout and how a job finds the master. Needs SHEPHERD_EXP_DIR (the shared folder).
#   $SHEPHERD_EXP_DIR/master.addr   the master's address (tcp://HOST:PORT), written by the
#                                   master's job once the master answers, removed when it starts
#   $SHEPHERD_EXP_DIR/state         the master's state directory (its journal)
#   $SHEPHERD_EXP_DIR/results       the experiment's results folder
#   $SHEPHERD_EXP_DIR/logs/         one log a program and Slurm job (and restart)
exp_dir=${SHEPHERD_EXP_DIR:?SHEPHERD_EXP_DIR is not set (submit with deploy/slurm/experiment/submit.sh)}
bin=${SHEPHERD_BIN_DIR:+$SHEPHERD_BIN_DIR/}
addr_file="$exp_dir/master.addr"
log_dir="$exp_dir/logs"
mkdir -p "$log_dir"
# Each program runs as a job step (srun): a signal to the job's steps (scancel -s) reaches it.
# The log file of PROGRAM in this job and restart.
log_file() { echo "$log_dir/$1-${SLURM_JOB_ID:-local}-${SLURM_RESTART_COUNT:-0}.log"; }
log() { echo "$(date -u +%FT%TZ) ${SLURM_JOB_NAME:-shepherd} ${SLURM_JOB_ID:-?}: $*"; }
# The address in master.addr, or nothing.
master_addr() { cat "$addr_file" 2>/dev/null || true; }
# Waits until master.addr names a master that answers; prints its address.
wait_for_master() {
  local addr
  while true; do
    addr=$(master_addr)
    if [[ -n "$addr" ]] && "${bin}shepherd" workers --master "$addr" --timeout-ms 2000 > /dev/null 2>&1; then
      echo "$addr"
      return 0
    fi
    sleep 2
  done
}

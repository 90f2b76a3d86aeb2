#!/usr/bin/env bash
# Submit Shepherd work to Slurm from the login node.
#
#   submit.sh [options] JOBFILE          one Slurm job: a master + workers that run JOBFILE to the
#                                         end, then stop (result in STATE_DIR/results/)
#   submit.sh --to-running STATE_DIR JOBFILE
#                                         submit JOBFILE to a service already running as a Slurm
#                                         job (started without a job file) that uses STATE_DIR
# Options:
#   --nodes N        worker nodes (default 1)
#   --threads T      simulator threads (CPUs) per worker node (default 4)
#   --time LIMIT     Slurm time limit (default 01:00:00)
#   --partition P    Slurm partition (default: the cluster's default)
#   --state-dir DIR  master state on shared storage (default ./shepherd-state)
#   --bin-dir DIR    folder with the shepherd binaries (default: where this script's build is, or PATH)
#   --port P         master port (default 5555); the status port is P+1
#   --wait           wait for the Slurm job to end and print the design it found
#   --sbatch-arg A   pass A to sbatch (repeatable)
# Prints the Slurm job id (or, with --to-running, the Shepherd job id).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
nodes=1 threads=4 time_limit=01:00:00 partition="" state_dir="$PWD/shepherd-state"
bin_dir="" port=5555 wait=0 to_running="" extra=()
if [[ -x "$here/../../build/cli/shepherd" ]]; then bin_dir=$(cd "$here/../../build" && pwd)/bin-links; fi

usage() { sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --nodes) nodes=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --time) time_limit=$2; shift 2 ;;
    --partition) partition=$2; shift 2 ;;
    --state-dir) state_dir=$2; shift 2 ;;
    --bin-dir) bin_dir=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --wait) wait=1; shift ;;
    --sbatch-arg) extra+=("$2"); shift 2 ;;
    --to-running) to_running=$2; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "submit.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) break ;;
  esac
done
[[ $# -eq 1 ]] || { echo "submit.sh: expected one JOBFILE (see --help)" >&2; exit 2; }
job_file=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
[[ -f "$job_file" ]] || { echo "submit.sh: no such job file '$1'" >&2; exit 2; }

# Binaries: a build tree has them in separate folders; gather links in one.
if [[ "$bin_dir" == */bin-links ]]; then
  build=$(dirname "$bin_dir")
  mkdir -p "$bin_dir"
  ln -sf "$build/cli/shepherd" "$bin_dir/shepherd"
  ln -sf "$build/master/shepherd-master" "$bin_dir/shepherd-master"
  ln -sf "$build/worker/shepherd-worker" "$bin_dir/shepherd-worker"
fi
shepherd_bin=${bin_dir:+$bin_dir/}shepherd

if [[ -n "$to_running" ]]; then
  addr_file="$to_running/master.addr"
  [[ -s "$addr_file" ]] || { echo "submit.sh: no running service: '$addr_file' is missing" >&2; exit 1; }
  exec "$shepherd_bin" submit "$job_file" --master "$(cat "$addr_file")"
fi

mkdir -p "$state_dir"
state_dir=$(cd "$state_dir" && pwd)
common=(--parsable --time="$time_limit" ${partition:+--partition="$partition"}
        --output="$state_dir/slurm-%j.out"
        --export="ALL,SHEPHERD_STATE_DIR=$state_dir,SHEPHERD_JOB_FILE=$job_file,SHEPHERD_PORT=$port,SHEPHERD_STATUS_PORT=$((port + 1))${bin_dir:+,SHEPHERD_BIN_DIR=$bin_dir}")
# Heterogeneous job: component 0 the master, component 1 the workers.
slurm_job=$(sbatch "${common[@]}" "${extra[@]}" --ntasks=1 --cpus-per-task=1 \
  : --nodes="$nodes" --ntasks-per-node=1 --cpus-per-task="$threads" "$here/shepherd.sbatch")
slurm_job=${slurm_job%%;*}
echo "$slurm_job"
if [[ $wait -eq 1 ]]; then
  # A job cancelled while pending makes `scontrol`/`sbatch --wait` look successful: check the
  # result file too.
  while squeue -h -j "$slurm_job" 2>/dev/null | grep -q .; do sleep 1; done
  result="$state_dir/results/slurm-$slurm_job.json"
  if [[ ! -s "$result" ]]; then
    echo "submit.sh: Slurm job $slurm_job ended without a result; see $state_dir/slurm-$slurm_job.out" >&2
    exit 1
  fi
  cat "$result"
fi

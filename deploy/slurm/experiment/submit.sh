#!/usr/bin/env bash
# Submit a whole experiment to Slurm as three requeueable jobs: a master, a job array of workers
# (one node an element) and the experiment client (docs/deploy.md has the recipe).
#
#   submit.sh [options] EXPFILE
# Options:
#   --dir DIR          shared folder every node reads and writes (default ./shepherd-experiment):
#                      DIR/state (master), DIR/results (the results folder), DIR/master.addr, DIR/logs
#   --workers N        worker jobs, one node each (default 1)
#   --threads T        CPUs (simulator threads) per worker (default 32)
#   --jobs-at-once J   design runs on the master at once (default 8, 16 from 16 workers on)
#   --port P           master port (default 5555); the status port is P+1
#   --time LIMIT       time limit of each job (default 1-00:00:00)
#   --partition P      Slurm partition (default: the cluster's default)
#   --bin-dir DIR      folder with shepherd, shepherd-master, shepherd-worker (default: this
#                      script's build tree, or PATH)
#   --sbatch-arg A     pass A to every sbatch (repeatable)
# Prints one line per job: "master ID", "workers ID", "client ID". Knobs of the jobs themselves
# (CURVE flags, the master's host): the environment, see master.sbatch, worker.sbatch, client.sbatch.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
dir="$PWD/shepherd-experiment" workers=1 threads=32 jobs_at_once="" port=5555
time_limit=1-00:00:00 partition="" bin_dir="" extra=()
if [[ -x "$here/../../../build/cli/shepherd" ]]; then bin_dir=$(cd "$here/../../../build" && pwd)/bin-links; fi

usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --dir) dir=$2; shift 2 ;;
    --workers) workers=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --jobs-at-once) jobs_at_once=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --time) time_limit=$2; shift 2 ;;
    --partition) partition=$2; shift 2 ;;
    --bin-dir) bin_dir=$2; shift 2 ;;
    --sbatch-arg) extra+=("$2"); shift 2 ;;
    -h|--help) usage ;;
    -*) echo "submit.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) break ;;
  esac
done
[[ $# -eq 1 ]] || { echo "submit.sh: expected one EXPFILE (see --help)" >&2; exit 2; }
[[ -f "$1" ]] || { echo "submit.sh: no such experiment file '$1'" >&2; exit 2; }
spec=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
[[ -z "$jobs_at_once" ]] && { jobs_at_once=8; (( workers >= 16 )) && jobs_at_once=16; }

if [[ "$bin_dir" == */bin-links ]]; then
  build=$(dirname "$bin_dir")
  mkdir -p "$bin_dir"
  ln -sf "$build/cli/shepherd" "$bin_dir/shepherd"
  ln -sf "$build/master/shepherd-master" "$bin_dir/shepherd-master"
  ln -sf "$build/worker/shepherd-worker" "$bin_dir/shepherd-worker"
fi
mkdir -p "$dir/logs"
dir=$(cd "$dir" && pwd)
env="ALL,SHEPHERD_EXP_DIR=$dir,SHEPHERD_DEPLOY_DIR=$here,SHEPHERD_PORT=$port${bin_dir:+,SHEPHERD_BIN_DIR=$bin_dir}"
common=(--parsable --requeue --time="$time_limit" ${partition:+--partition="$partition"}
        --output="$dir/logs/slurm-%x-%j.out" "${extra[@]}")
master=$(sbatch "${common[@]}" --export="$env" --nodes=1 --ntasks=1 --cpus-per-task=2 "$here/master.sbatch")
master=${master%%;*}
echo "master $master"
workers_job=$(sbatch "${common[@]}" --export="$env" --array="1-$workers" --nodes=1 --ntasks=1 \
  --cpus-per-task="$threads" --output="$dir/logs/slurm-%x-%A_%a.out" "$here/worker.sbatch")
workers_job=${workers_job%%;*}
echo "workers $workers_job"
client=$(sbatch "${common[@]}" --nodes=1 --ntasks=1 --cpus-per-task=1 \
  --export="$env,SHEPHERD_EXP_FILE=$spec,SHEPHERD_JOBS_AT_ONCE=$jobs_at_once,SHEPHERD_CANCEL_JOBS=$master $workers_job" \
  "$here/client.sbatch")
client=${client%%;*}
echo "client $client"

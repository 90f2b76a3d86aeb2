#!/usr/bin/env bash
# End-to-end test of the experiment recipe (deploy/slurm/experiment) on a throw-away local
# Slurm cluster: a master, two workers (a job array) and the experiment client as requeueable
# Slurm jobs run a small experiment; during the run the client's job, a worker's job and the
# master's job are each killed (SIGKILL to every process of the job) and requeued (scontrol
# requeue; the local cluster starts a requeued job about 11 s later); the
# requeued master listens on another port (SHEPHERD_MOVE_PORT=1), so the others must find it
# through master.addr. The results folder must then be byte-identical to an uninterrupted
# `shepherd experiment --local` run of the same experiment. Needs root, slurm-wlm and munge
# (skipped with 77 without them, failed under CI=true).
# Usage: slurm_experiment_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd)
src=$(cd "${2:?source dir}" && pwd)
source "$src/tests/deploy/slurm_test_lib.sh"
slurm_test_require

work=$(mktemp -d /tmp/shepherd-slurm-exp-test.XXXXXX)
chmod 755 "$work"
exp="$work/exp"
cleanup() {
  [[ -n "${local_pid:-}" ]] && kill "$local_pid" 2>/dev/null || true
  scancel --full -s KILL $(squeue -h -o %i 2>/dev/null) 2>/dev/null || true
  sleep 1
  "$src/deploy/slurm/testing/local-cluster.sh" stop "$work/cluster" || true
  # Programs of this test's binaries still running (the jobs' should be gone with the cluster).
  for pid in $(pgrep -f "$work/bin/shepherd" || true); do kill -9 "$pid" 2>/dev/null || true; done
  if [[ "${KEEP:-0}" != 1 ]]; then rm -rf "$work"; else echo "slurm_experiment_test: kept $work"; fi
}
trap cleanup EXIT
fail() {
  echo "slurm_experiment_test: FAILED: $*"
  squeue -a 2>/dev/null || true
  for f in "$exp"/logs/*; do echo "--- $f"; tail -15 "$f"; done
  exit 1
}

slurm_test_cluster "$work" 2 4
export SHEPHERD_MASTER_HOST=127.0.0.1 SHEPHERD_MOVE_PORT=1
# Below the ephemeral range (32768-60999) and the local cluster's ports' top (31999), with room
# for the moved master's ports (+2 a restart, status +1).
port=$(( 20000 + RANDOM % 11000 ))
# 2 scenarios x 4 methods x 2 runs = 16 runs, 8 of them design runs of 1 500 simulations: long
# enough (about 1.5 min) that every kill and requeue happens well before the end, now that the
# simulator is fast (at 500 the experiment ended before the killed worker's job ran again).
cat > "$work/test.txtpb" <<SPEC
name: "slurm-exp-test"
seed: 11
scenarios: ["aggregation-c1", "herding-c1"]
runs: 2
budget: 1500
frace { iterations: 2 }
evolution { population: 10 elites: 2 seeds_per_generation: 2 }
SPEC
total=16

start=$(date +%s)
# The uninterrupted reference, beside the cluster's run (which waits for requeues much of the time).
"$build/cli/shepherd" experiment "$work/test.txtpb" --local --threads 1 --out "$work/local" > "$work/local.log" 2>&1 &
local_pid=$!
ids=$("$src/deploy/slurm/experiment/submit.sh" --dir "$exp" --workers 2 --threads 1 \
  --jobs-at-once 2 --time 00:15:00 --bin-dir "$work/bin" --port "$port" "$work/test.txtpb")
echo "$ids"
master=$(awk '$1 == "master" {print $2}' <<< "$ids")
workers=$(awk '$1 == "workers" {print $2}' <<< "$ids")
client=$(awk '$1 == "client" {print $2}' <<< "$ids")

state_of() { scontrol show job "$1" -o 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
rows() { local n=1; [[ -f "$exp/results/designs.csv" ]] && n=$(wc -l < "$exp/results/designs.csv"); echo $(( n > 0 ? n - 1 : 0 )); }
elapsed() { echo $(( $(date +%s) - start )); }
wait_for() {  # wait_for WHAT CONDITION...: up to 480 s from the start of the test
  local what=$1; shift
  until "$@"; do
    (( $(elapsed) < 480 )) || fail "timed out waiting for $what"
    sleep 1
  done
}
at_least_rows() { (( $(rows) >= $1 )); }
running() { [[ "$(state_of "$1")" == RUNNING ]]; }
not_running() { [[ "$(state_of "$1")" != RUNNING ]]; }
# Kills job $1 outright (every process of it, the batch shell included) and requeues it, while
# the experiment is not complete.
kill_and_requeue() {
  local id=$1 what=$2
  (( $(rows) < total )) || fail "the experiment ended before the $what was killed (make it longer)"
  echo "slurm_experiment_test: $(elapsed) s: killing the $what (job $id) at $(rows) of $total runs"
  # SIGKILL to every process of the job at once (its batch shell, srun, the program), as a
  # crash would. (`scancel -s KILL` does not: Slurm turns it into SIGTERM, then SIGKILL after
  # KillWait, and the programs stop cleanly.)
  # The job's processes: those whose environment says SLURM_JOB_ID=<its id> (`scontrol
  # listpids` asks the slurmd of this host's name, which the virtual nodes do not have).
  local numeric pids="" p
  numeric=$(scontrol show job "$id" -o | grep -o 'JobId=[0-9]*' | head -1 | cut -d= -f2)
  for p in /proc/[0-9]*; do
    { tr '\0' '\n' < "$p/environ"; } 2>/dev/null | grep -qx "SLURM_JOB_ID=$numeric" && pids+=" ${p#/proc/}"
  done
  [[ -n "$pids" ]] || fail "no process of job $numeric found"
  kill -9 $pids
  wait_for "the $what's job to end" not_running "$id"
  scontrol requeue "$id" || fail "scontrol requeue $id refused"
  wait_for "the $what's job to run again" running "$id"
}

wait_for "the client" running "$client"
wait_for "2 runs" at_least_rows 2
kill_and_requeue "$client" client
wait_for "5 runs" at_least_rows 5
kill_and_requeue "${workers}_1" worker
wait_for "8 runs" at_least_rows 8
kill_and_requeue "$master" master
wait_for "the experiment's end" not_running "$client"
echo "slurm_experiment_test: $(elapsed) s: the client's job is $(state_of "$client")"
[[ "$(state_of "$client")" == COMPLETED ]] || fail "the client's job ended $(state_of "$client")"
(( $(rows) == total )) || fail "designs.csv has $(rows) rows, expected $total"

# Every killed job ran again, the client followed a job it had submitted before its kill, the
# master resumed from its journal on its new port and the workers found it there.
for id in "$client" "${workers}_1" "$master"; do
  scontrol show job "$id" -o | grep -q 'Restarts=[1-9]' || fail "job $id was not restarted"
done
grep -q "following job" "$exp"/logs/client-* || fail "the requeued client did not follow its jobs"
[[ "$(cat "$exp/master.addr")" == "tcp://127.0.0.1:$((port + 2))" ]] || fail "master.addr is $(cat "$exp/master.addr")"
grep -q "master moved to tcp://127.0.0.1:$((port + 2))" "$exp"/logs/slurm-shepherd-worker-* ||
  fail "no worker followed the master to its new port"
# The client's job cancelled the master's and the workers' jobs at the end.
wait_for "the master's and workers' jobs to end" not_running "$master"
wait_for "the master's and workers' jobs to end" not_running "${workers}_2"

wait "$local_pid" || { cat "$work/local.log"; fail "the --local run failed"; }
for f in evaluations.csv designs.csv assessment.csv experiment.txtpb; do
  cmp "$exp/results/$f" "$work/local/$f" || fail "$f differs from the --local run's"
done
diff -r "$exp/results/designs" "$work/local/designs" || fail "designs/ differs from the --local run's"
echo "slurm_experiment_test: passed in $(elapsed) s ($(wc -l < "$work/local/evaluations.csv") evaluation rows identical)"

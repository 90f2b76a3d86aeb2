#!/usr/bin/env bash
# End-to-end test of deploy/slurm for real: a throw-away Slurm cluster on this machine (munged,
# slurmctld and two slurmd as virtual nodes on 127.0.0.1), the batch script submitted through
# deploy/slurm/submit.sh with a small design job, its result checked, every daemon stopped.
# Needs root, slurm-wlm and munge (scripts/install-deps.sh --with-extras). Without them it is
# skipped (exit 77), except under CI=true, where it fails.
# Usage: slurm_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd)
src=$(cd "${2:?source dir}" && pwd)

source "$src/tests/deploy/slurm_test_lib.sh"
slurm_test_require

work=$(mktemp -d /tmp/shepherd-slurm-test.XXXXXX)
chmod 755 "$work"
cluster="$work/cluster"
cleanup() {
  "$src/deploy/slurm/testing/local-cluster.sh" stop "$cluster" || true
  # Anything the job left behind (it should have stopped its master and workers itself).
  pkill -f "shepherd-(master|worker).*$work" 2>/dev/null || true
  if [[ "${KEEP:-0}" != 1 ]]; then rm -rf "$work"; else echo "slurm_test: kept $work"; fi
}
trap cleanup EXIT

slurm_test_cluster "$work" 2 2

# The virtual nodes' names do not resolve; every node is this machine.
export SHEPHERD_MASTER_HOST=127.0.0.1
# Below Linux's ephemeral range (32768-60999), so no client connection of an earlier test (the
# connection storms of e2e_memory_test leave thousands) holds the port or the status port after it.
port=$(( 20000 + RANDOM % 12000 ))
cat > "$work/job.txtpb" <<JOB
name: "slurm-test"
method: METHOD_PISTACCHIO
scenario: "aggregation-c1"
budget: 1100
seed: 7
JOB


start=$(date +%s)
set +e
result=$(timeout 600 "$src/deploy/slurm/submit.sh" --nodes 1 --threads 2 --time 00:10:00 \
  --state-dir "$work/state" --bin-dir "$work/bin" --port "$port" --wait "$work/job.txtpb")
rc=$?
set -e
echo "slurm_test: submit.sh exit $rc after $(( $(date +%s) - start )) s"
echo "$result"
if [[ $rc -ne 0 ]]; then
  echo "--- slurm job output"; cat "$work"/state/slurm-*.out 2>/dev/null || true
  echo "--- master log"; cat "$work"/state/logs/*/master.log 2>/dev/null | tail -20 || true
  echo "--- workers log"; cat "$work"/state/logs/*/workers.log 2>/dev/null | tail -20 || true
  exit 1
fi
# The result names a Pistacchio design (an FSM string) and its cost.
grep -q -- '--nstates' <<< "$result" || { echo "slurm_test: no FSM string in the result"; exit 1; }
grep -qi '"cost"\|estimated' <<< "$result" || { echo "slurm_test: no cost in the result"; exit 1; }
# Logs per job, the master's address on the state dir, and nothing left running.
ls "$work"/state/logs/*/master.log "$work"/state/logs/*/workers.log > /dev/null
[[ -s "$work/state/master.addr" ]]
sleep 1
if pgrep -f "shepherd-(master|worker).*$work" > /dev/null; then
  echo "slurm_test: master or workers still running after the job ended"; exit 1
fi
echo "slurm_test: passed"

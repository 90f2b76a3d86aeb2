#!/usr/bin/env bash
# Runs the commands of README.md as written, on short jobs, and fails at the first that fails
# (CI: .ci/run, after the test suite; about 3 minutes on 2 cores). Run it from a clone after a
# build: BUILD_DIR (default build) holds cli/shepherd, master/shepherd-master and
# worker/shepherd-worker.
#
# The scripts run in the clone (as the README says); the other commands in a scratch folder
# whose build/ and configs/ are links to this clone's, so that they are the README's text and
# write nothing into the clone. Every command
# line of README.md's ```sh blocks must appear in this script (checked first): a README command
# this script does not run is an error, so the two cannot drift apart.
#
# As written, except:
# - MASTER (a placeholder for the master's host) is 127.0.0.1;
# - short jobs: scripts/quickstart.sh runs with JOB= a 1 100-simulation Pistacchio job, and the
#   service section submits a 400-simulation EvoCMY job for configs/jobs/evocmy-quick.txtpb
#   (the 8 000-simulation jobs are the same commands, 15 times longer);
# - P.txt, ./runner, I.txt and scenario.txt (placeholders for the user's tuning problem) are
#   bench/synthetic's sphere3 problem and its target runner; old-irace.csv is the first half of
#   that problem's log; the tune on configs/irace/scenario.txt runs 5 s episodes.
# Not run, and why:
# - scripts/test.sh: CI runs it just before this script (the whole suite, ~12 minutes); running
#   it again here would only repeat it;
# - the cluster section (deploy/slurm/submit.sh, deploy/systemd units): they need a Slurm
#   cluster or systemd as the init system; tests/deploy/slurm_test.sh runs the Slurm path on a
#   local cluster in CI.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${BUILD_DIR:-$repo/build}" && pwd)
readme="$repo/README.md"
self="$repo/scripts/readme_check.sh"

# 1. Every command line of the README's sh blocks is in this script.
missing=0
while IFS= read -r line; do
  command=${line%%  #*}                      # without the trailing comment
  command=${command%"${command##*[! ]}"}     # without trailing blanks
  [[ -z "$command" || "$command" == \#* ]] && continue
  if ! grep -qF -- "$command" "$self"; then
    echo "readme_check: README.md command not run by scripts/readme_check.sh: $command" >&2
    missing=1
  fi
done < <(awk '/^```sh/ { on = 1; next } /^```/ { on = 0 } on' "$readme")
[[ $missing -eq 0 ]] || exit 1

scratch=$(mktemp -d /tmp/shepherd-readme-XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT
cd "$scratch"
ln -s "$build" build
ln -s "$repo/configs" configs
export PATH="$build/cli:$build/master:$build/worker:$PATH"

step() { echo "readme_check: $*" >&2; }
# run 'COMMAND': the README's text, MASTER and the long job replaced (see above).
run() {
  local text=${1//MASTER/127.0.0.1}
  text=${text//configs\/jobs\/evocmy-quick.txtpb/$scratch/evocmy-short.txtpb}
  step "$text"
  bash -c "$text"
}
# start 'COMMAND &': the same, in the background, remembered for the cleanup.
start() {
  local text=${1//MASTER/127.0.0.1}
  text=${text% &}
  step "$text &"
  bash -c "exec $text" > "$scratch/$2.log" 2>&1 &
  pids+=($!)
}
# Waits until the master answers on 127.0.0.1:5555 (at most 20 s).
wait_for_master() {
  for _ in $(seq 100); do
    if shepherd workers "$@" > /dev/null 2>&1; then return 0; fi
    sleep 0.2
  done
  echo "readme_check: the master did not answer" >&2
  cat "$scratch"/master*.log >&2 || true
  return 1
}
stop_service() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=()
}

cat > pistacchio-short.txtpb <<'EOF'
name: "readme-check-pistacchio"
method: METHOD_PISTACCHIO
scenario: "herding-c2"
budget: 1100
seed: 1
EOF
cat > evocmy-short.txtpb <<'EOF'
name: "readme-check-evocmy"
method: METHOD_EVOCMY
scenario: "herding-c2"
budget: 400
seed: 1
engine {
  evolution { population: 20 elites: 4 seeds_per_generation: 5 }
}
EOF

# 2. Two commands.
step "JOB=pistacchio-short.txtpb scripts/quickstart.sh"
(cd "$repo" && JOB="$scratch/pistacchio-short.txtpb" BUILD_DIR="$build" JOBS=2 \
  bash -c 'scripts/quickstart.sh    # installs the packages, builds, designs a herding swarm (a few minutes)') \
  | tee quickstart.out | tail -4
grep -q "^best design: " quickstart.out
grep -q "^evaluations: /" quickstart.out  # the CSV's path on the master's disk, as the README says
step "skipped: scripts/test.sh (CI ran it just before)"

# 3. Using the service.
start 'shepherd-master --listen tcp://0.0.0.0:5555 --status tcp://0.0.0.0:5556 --state-dir state &' master
wait_for_master
start 'shepherd-worker --master tcp://MASTER:5555 &' worker
job=$(run 'shepherd submit configs/jobs/evocmy-quick.txtpb --master tcp://MASTER:5555')
[[ "$job" == 1 ]]
run 'shepherd watch 1 --master tcp://MASTER:5555' | tail -1
run 'shepherd result 1 --master tcp://MASTER:5555' | tee result.out
grep -q "^evaluations: /" result.out
run 'shepherd result 1 --evaluations evals.csv --master tcp://MASTER:5555'
[[ $(wc -l < evals.csv) -eq 401 ]]
run 'shepherd jobs --last 5'
run 'shepherd status 1'
run 'shepherd workers'
start 'shepherd dashboard --master tcp://MASTER:5555 &' dashboard
# The page and its state over plain HTTP (bash's /dev/tcp: no curl on a bare machine).
dashboard_state=""
for _ in $(seq 50); do
  if exec 3<> /dev/tcp/127.0.0.1/8080; then
    printf 'GET /api/state HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n' >&3
    dashboard_state=$(cat <&3)
    exec 3<&-
    [[ -n "$dashboard_state" ]] && break
  fi 2> /dev/null
  sleep 0.2
done
grep -q '^HTTP/1.[01] 200' <<< "$dashboard_state"
jobs_json=$(run 'shepherd jobs --json')
grep -q '"budget":400,' <<< "$jobs_json"  # the JSON convention: int64 fields as numbers
second=$(shepherd submit "$scratch/pistacchio-short.txtpb")
run "shepherd cancel $second"
stop_service

# 4. Simulating, designing, tuning.
B=build/cli
export B
run '$B/shepherd simulate --scenario herding-c2 --seed 1 --json' | tail -1
run '$B/shepherd simulate --scenario herding-c2 --seeds 1-20 --shepherd manual' | tail -1
run '$B/shepherd simulate --scenario aggregation-c1 --seed 3 --shepherd "--nstates 1 --s0 8 --clr0 4 --cle0 5" \
                     --trace trace.csv'
run '$B/shepherd sense --scene configs/scenes/example.txtpb --json' | tail -1
run '$B/shepherd sense --scene configs/scenes/example.txtpb --steps 10 --wheels 0,12' | tail -1
run '$B/shepherd design --method pistacchio --scenario herding-c2 --budget 2000 --seed 1' 2>/dev/null | tail -1
run '$B/shepherd design --method evocmy --scenario dispersion-c2 --budget 2000 --seed 1' 2>/dev/null | tail -1
run '$B/shepherd design --method pistacchio --scenario aggregation-c1 --budget 2000 --seed 1 --dot fsm.dot' 2>/dev/null | tail -1
run '$B/shepherd design --method pistacchio --scenario aggregation-c1 --budget 2000 --seed 1 --svg fsm.svg' 2>/dev/null | tail -1
grep -q "<svg" fsm.svg
if command -v dot > /dev/null; then
  run 'dot -Tsvg fsm.dot -o fsm.svg'
  grep -q "<svg" fsm.svg
else
  step "skipped: dot -Tsvg fsm.dot -o fsm.svg (Graphviz not installed: scripts/install-deps.sh --with-extras)"
fi
run '$B/shepherd replay --scenario herding-c2 --shepherd manual --seed 1 --out herding.html'
grep -q "<html" herding.html
cp "$repo/bench/synthetic/sphere3.txt" P.txt
cp "$repo/bench/synthetic/sphere3-instances.txt" I.txt
printf '#!/bin/sh\nexec %s "$@"\n' "$build/bench/synthetic_target" > runner
chmod +x runner
cat > scenario.txt <<'EOF'
parameterFile = "P.txt"
trainInstancesFile = "I.txt"
trainInstancesDir = ""
targetRunner = "./runner"
maxExperiments = 300
seed = 1
digits = 4
EOF
run '$B/shepherd tune --parameters P.txt --target-runner ./runner --instances I.txt --budget 1000 --seed 1 --parallel 2' 2>/dev/null | tail -1
tune_json=$(run '$B/shepherd tune --scenario scenario.txt --json' 2>/dev/null)
grep -q '"runs_used":' <<< "$tune_json"
# A killed run's log (its first half: whole lines, as a kill leaves it) resumed from.
head -n $(( $(wc -l < irace.csv) / 2 )) irace.csv > old-irace.csv
run '$B/shepherd tune -s scenario.txt --recovery-file old-irace.csv' 2>/dev/null | tail -1
# irace's scenario file and flags on the shipped Pistacchio problem; short episodes
# (SHEPHERD_EVALUATE_OPTIONS, read by configs/irace/target-runner), as the other short jobs here.
export SHEPHERD_EVALUATE_OPTIONS="--control-steps 50"
run '$B/shepherd tune -s configs/irace/scenario.txt --max-experiments 1100' 2>/dev/null | tail -1
test -s irace.csv
check_out=$(run '$B/shepherd tune -s configs/irace/scenario.txt --check')
grep -q 'Check successful' <<< "$check_out"
unset SHEPHERD_EVALUATE_OPTIONS

# 5. The paper's experiment.
run '$B/shepherd experiment configs/experiments/quick.txtpb --out results/quick' | tail -1
run '$B/shepherd report results/quick' | tail -1
test -s results/quick/report/report.html

# 6. Security (CURVE), on this machine.
run 'shepherd keygen --out keys --name master'
run 'shepherd keygen --out keys --name node1'
run 'shepherd keygen --out keys --name alice'
run 'mkdir -p allowed/workers allowed/clients'
run 'cp keys/node1.pub allowed/workers/ && cp keys/alice.pub allowed/clients/'
start 'shepherd-master --state-dir state --curve-secret-key keys/master.key --curve-allowed-dir allowed' master-curve
wait_for_master --curve-master-key keys/master.pub --curve-key keys/alice.key
start 'shepherd-worker --curve-master-key keys/master.pub --curve-key keys/node1.key' worker-curve
run 'shepherd jobs --curve-master-key keys/master.pub --curve-key keys/alice.key'
stop_service
step "skipped: deploy/slurm/submit.sh and deploy/systemd (need a Slurm cluster or systemd)"
step "every README command ran"

#!/bin/bash
# Compares the shape of `shepherd tune`'s and irace 3.5's races on a synthetic problem: every
# target-runner call is logged (configuration ID, instance position, seed), and per run we count
# calls, distinct configurations, distinct (instance, seed) rows, the runs of the returned
# configuration and the configurations raced on 10 rows or more. Random streams differ, so runs
# are not equal seed by seed; the means over seeds must agree if the races are built the same.
# Usage: bench/synthetic/race_shape.sh BUILD_DIR PROBLEM BUDGET "SEEDS"
# Prints one line per tool with the means over the seeds (see bench/synthetic/race_shape.R).
set -euo pipefail
build=$(realpath "$1")
problem=$2
budget=$3
seeds=$4
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/runner.sh" <<RUNNER
#!/bin/bash
echo "\$1 \$2 \$3" >> "\$TRACE_LOG"
exec "$build/bench/synthetic_target" "\$@"
RUNNER
chmod +x "$work/runner.sh"
for tool in shepherd irace; do
  for seed in $seeds; do
    export TRACE_LOG=$work/$tool-$seed.calls
    : > "$TRACE_LOG"
    if [ "$tool" = irace ]; then
      mkdir -p "$work/exec"
      cat > "$work/scenario.txt" <<SCEN
parameterFile = "$here/$problem.txt"
trainInstancesFile = "$here/$problem-instances.txt"
trainInstancesDir = ""
targetRunner = "$work/runner.sh"
maxExperiments = $budget
seed = $seed
logFile = ""
execDir = "$work/exec"
SCEN
      best=$(/usr/lib/R/site-library/irace/bin/irace --scenario "$work/scenario.txt" 2>&1 |
             awk 'f == 1 { print $1; f = 2 } /^# Best configurations as commandlines/ { f = 1 }')
    else
      best=$("$build/cli/shepherd" tune --parameters "$here/$problem.txt" --target-runner "$work/runner.sh" \
             --instances "$here/$problem-instances.txt" --budget "$budget" --seed "$seed" 2>/dev/null |
             sed -n 's/^configuration: //p')
    fi
    echo "$tool $seed $best" >> "$work/best.txt"
  done
done
Rscript "$here/race_shape.R" "$work"

#!/bin/bash
# Compares `shepherd tune` with irace 3.5 on the synthetic problems at equal budgets.
# Usage: bench/synthetic/compare.sh BUILD_DIR METHOD [SEEDS [PROBLEMS]] > results.tsv
#   METHOD: irace | shepherd.  Prints: method problem budget seed quality best-commandline
# (quality: the noise-free objective of the final design, 0 at the optimum; lower is better.)
set -euo pipefail
build=$(realpath "$1")
method=$2
seeds=${3:-"1 2 3 4 5 6 7 8 9 10"}
problems=${4:-"sphere3:300 mixed8:500 cond20:1000"}
here=$(cd "$(dirname "$0")" && pwd)
target=$build/bench/synthetic_target
irace=/usr/lib/R/site-library/irace/bin/irace
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for spec in $problems; do
  problem=${spec%%:*}
  budget=${spec##*:}
  for seed in $seeds; do
    # One scenario file, read by both tools (shepherd tune --scenario reads irace's format).
    cat > "$work/scenario.txt" <<SCEN
parameterFile = "$here/$problem.txt"
trainInstancesFile = "$here/$problem-instances.txt"
trainInstancesDir = ""
targetRunner = "$target"
maxExperiments = $budget
seed = $seed
logFile = ""
execDir = "$work"
SCEN
    if [ "$method" = irace ]; then
      best=$("$irace" --scenario "$work/scenario.txt" 2>&1 |
             awk 'f == 1 { sub(/^[0-9]+ +/, ""); print; f = 2 } /^# Best configurations as commandlines/ { f = 1 }')
    else
      best=$("$build/cli/shepherd" tune --scenario "$work/scenario.txt" 2>/dev/null |
             sed -n 's/^controller: //p')
    fi
    # shellcheck disable=SC2086
    quality=$("$target" --quality "$problem" $best)
    printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$method" "$problem" "$budget" "$seed" "$quality" "$best"
  done
done

#!/bin/bash
# Feeds `shepherd tune` and irace 3.5 the same costs and compares their first races.
# Usage: bench/synthetic/first_race_check.sh BUILD_DIR SALT BUDGET [PROBLEM]
# The target runner here is stateful: the k-th call for configuration ID costs a fixed
# function of (SALT, ID, k). In the first race every configuration runs the rows in order, so
# both tools see exactly the same cost matrix whatever their random streams, and their races
# must evaluate each configuration the same number of times (eliminations, stop, elites).
# Prints: SALT tool runs-per-configuration-in-the-first-race (a configuration that became an
# elite shows one more run: its first run of the second race). The two lines must be equal.
set -euo pipefail
build=$(realpath "$1")
salt=$2
budget=$3
problem=${4:-sphere3}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/runner.sh" <<'EOF'
#!/bin/bash
id=$1
k=$(( $(cat "$RACE_DIR/c$id" 2>/dev/null || echo 0) + 1 ))
echo "$k" > "$RACE_DIR/c$id"
echo "$id" >> "$RACE_DIR/trace"
awk -v id="$id" -v k="$k" -v salt="$SALT" 'BEGIN { srand(salt * 100003 + id * 1009 + k)
  printf "%.6f\n", (id * 7919 % 13) * 0.15 + rand() * 2 + (k % 3) * 0.1 }'
EOF
chmod +x "$work/runner.sh"
for tool in irace shepherd; do
  d=$work/$tool
  mkdir -p "$d"
  export RACE_DIR=$d SALT=$salt
  if [ "$tool" = irace ]; then
    cat > "$d/scenario.txt" <<SCEN
parameterFile = "$here/$problem.txt"
trainInstancesFile = "$here/$problem-instances.txt"
trainInstancesDir = ""
targetRunner = "$work/runner.sh"
maxExperiments = $budget
seed = $salt
logFile = ""
execDir = "$d"
SCEN
    /usr/lib/R/site-library/irace/bin/irace --scenario "$d/scenario.txt" > "$d/out.txt" 2>&1
  else
    "$build/cli/shepherd" tune --parameters "$here/$problem.txt" --target-runner "$work/runner.sh" \
      --instances "$here/$problem-instances.txt" --budget "$budget" --seed "$salt" > "$d/out.txt" 2>&1
  fi
  # The first race: calls until an id above the first step's largest appears.
  counts=$(awk '{ id = $1 + 0
                  if (!fixed) { if (id > n1) n1 = id; else fixed = 1 }
                  if (fixed && id > n1) exit
                  c[id]++ }
                END { for (i = 1; i <= n1; i++) printf " %d", c[i] }' "$d/trace")
  printf '%s\t%s\t%s\n' "$salt" "$tool" "$counts"
done

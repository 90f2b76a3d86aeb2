#!/bin/bash
# Pistacchio and EvoCMY designs at a small budget against R-Walk, one scenario per mission.
# Usage: bench/design_vs_rwalk.sh BUILD_DIR [BUDGET] [SCENARIOS] > results.tsv
# Each design run uses seed 1; every controller is then assessed on the same 20 fresh seeds
# (100000-100019, never used by the engines, whose seeds are below 2^31 from their own Rng).
# Prints: scenario method mean-cost median-cost design-seconds controller-file
set -euo pipefail
build=$(realpath "$1")
budget=${2:-2000}
scenarios=${3:-"aggregation-c1 dispersion-c1 herding-c1"}
shepherd=$build/cli/shepherd
out=${OUT_DIR:-$(mktemp -d)}
mkdir -p "$out"
assess() {  # scenario controller-text -> "mean median"
  "$shepherd" simulate --scenario "$1" --seeds 100000-100019 --shepherd "$2" --json |
    grep '"cost":' | sed -E 's/.*"cost":([^,}]*).*/\1/' | sort -g |  # not the final summary object
    awk '{ v[NR] = $1; s += $1 } END { m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.6g\t%.6g", s / NR, m }'
}
for scenario in $scenarios; do
  printf '%s\trwalk\t%s\t-\t-\n' "$scenario" "$(assess "$scenario" rwalk)"
  for method in pistacchio evocmy; do
    file=$out/$scenario-$method.txt
    start=$(date +%s)
    "$shepherd" design --method "$method" --scenario "$scenario" --budget "$budget" --seed 1 \
      --threads 2 --json 2>/dev/null | sed -E 's/.*"controller": "(.*)"\}$/\1/' > "$file"
    seconds=$(( $(date +%s) - start ))
    printf '%s\t%s\t%s\t%s\t%s\n' "$scenario" "$method" "$(assess "$scenario" "$file")" "$seconds" "$file"
  done
done

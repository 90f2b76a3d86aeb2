#!/usr/bin/env python3
"""The paper's Fig. 3 statistic from an experiment folder's assessment.csv.

  scripts/paper_ranks.py DIR [--bootstrap 2000]

Garzon Ramos & Birattari's Fig. 3 ranks, in each scenario, every observation of every method
together (4 methods x 10 observations: ranks 1-40, ties get their mean rank, lower cost = lower
rank) and plots each method's average rank over its 90 observations. `shepherd report`'s
Friedman test instead ranks the methods' medians within each scenario (ranks 1-4, summed over
the 9 scenarios). This prints the paper's statistic, with a percentile bootstrap interval that
resamples observations within each method and scenario (seeded, so the output is repeatable).
"""
import argparse
import csv
import random
import sys
from collections import defaultdict

ORDER = ["rwalk", "manual", "evocmy", "pistacchio"]
NAMES = {"rwalk": "R-Walk", "manual": "Manual", "evocmy": "EvoCMY", "pistacchio": "Pistacchio"}


def mean_ranks(values):
    """Ranks 1..n of values (ties share their mean rank)."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return ranks


def average_ranks(costs):
    """costs[scenario][method] = list of costs -> {method: average rank over all scenarios}."""
    total, count = defaultdict(float), defaultdict(int)
    for by_method in costs.values():
        pairs = [(m, c) for m, cs in by_method.items() for c in cs]
        for (m, _), r in zip(pairs, mean_ranks([c for _, c in pairs])):
            total[m] += r
            count[m] += 1
    return {m: total[m] / count[m] for m in total}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--bootstrap", type=int, default=2000)
    args = parser.parse_args()
    costs = defaultdict(lambda: defaultdict(list))
    try:
        with open(f"{args.folder}/assessment.csv", newline="") as f:
            for row in csv.DictReader(f):
                costs[row["scenario"]][row["method"]].append(float(row["cost"]))
    except (OSError, KeyError, ValueError) as e:
        sys.exit(f"paper_ranks: cannot read {args.folder}/assessment.csv: {e}")
    point = average_ranks(costs)
    rng = random.Random(2024)
    samples = defaultdict(list)
    for _ in range(args.bootstrap):
        resampled = {s: {m: [rng.choice(cs) for _ in cs] for m, cs in bm.items()}
                     for s, bm in costs.items()}
        for m, r in average_ranks(resampled).items():
            samples[m].append(r)
    n = len(next(iter(costs.values())))
    print(f"average rank (ranks 1-{sum(len(c) for c in next(iter(costs.values())).values())} "
          f"within each of {len(costs)} scenarios, {n} methods), 95% bootstrap interval")
    for m in [m for m in ORDER if m in point]:
        s = sorted(samples[m])
        lo, hi = s[int(0.025 * len(s))], s[int(0.975 * len(s)) - 1]
        print(f"  {NAMES[m]:<11} {point[m]:6.2f}   [{lo:.2f}, {hi:.2f}]")


if __name__ == "__main__":
    main()

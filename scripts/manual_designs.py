#!/usr/bin/env python3
"""Median cost of the manual designs against R-Walk, per scenario (hand-design helper).

  scripts/manual_designs.py [--shepherd-bin B] [--design-seeds 1-100] [--seeds 1000-1099]
        [--scenario S ...] [--candidate 'FSM string' ...] [--markdown]

Designs are made on the design seeds and reported on fresh seeds nobody tuned them on
(--seeds, the report range; default 1000-1099). For each scenario: the shipped manual design
(configs/manual/<scenario>.fsm) and R-Walk on both ranges, as `shepherd simulate --seeds A-B
--json` reports them, and each candidate on the design range (candidates are what a designer is
still choosing between, so they never see the report range). Lower cost is better. On the
report range it also prints the one-sided Wilcoxon rank-sum p of "Manual's costs are lower than
R-Walk's" (normal approximation with the tie correction; ties share their mean rank). Exits 1 if
some design does not beat R-Walk by median on the report range.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paper_ranks import mean_ranks  # noqa: E402

SCENARIOS = [f"{m}-{s}" for m in ("aggregation", "dispersion", "herding") for s in ("c1", "c2", "c3")]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def costs(binary, scenario, shepherd, seeds):
    out = subprocess.run([binary, "simulate", "--scenario", scenario, "--seeds", seeds,
                          "--json", "--shepherd", shepherd],
                         check=True, capture_output=True, text=True).stdout
    # One object per episode, then a final {"summary": ...} object (docs/service.md).
    rows = [json.loads(line) for line in out.splitlines() if line.strip()]
    return [r["cost"] for r in rows if "cost" in r]


def median_cost(binary, scenario, shepherd, seeds):
    return statistics.median(costs(binary, scenario, shepherd, seeds))


def rank_sum_less_p(x, y):
    """One-sided p of the rank-sum test that x's values are lower than y's (normal approx.)."""
    n, m = len(x), len(y)
    ranks = mean_ranks(x + y)
    w = sum(ranks[:n])
    mean = n * (n + m + 1) / 2.0
    ties = {}
    for v in x + y:
        ties[v] = ties.get(v, 0) + 1
    t = sum(c ** 3 - c for c in ties.values())
    var = n * m / 12.0 * ((n + m + 1) - t / ((n + m) * (n + m - 1)))
    if var <= 0:
        return 1.0
    z = (w - mean + 0.5) / math.sqrt(var)  # continuity correction toward the null
    return 0.5 * math.erfc(-z / math.sqrt(2.0))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--shepherd-bin", default=os.path.join(ROOT, "build", "cli", "shepherd"))
    ap.add_argument("--design-seeds", default="1-100", help="seeds the designs were made on")
    ap.add_argument("--seeds", default="1000-1099",
                    help="report seeds, never used while designing")
    ap.add_argument("--scenario", action="append")
    ap.add_argument("--candidate", action="append", default=[],
                    help="an FSM string to try, on the design seeds only")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    scenarios = args.scenario or SCENARIOS
    d, r = args.design_seeds, args.seeds
    if args.markdown:
        print(f"| scenario | Manual, seeds {d} | R-Walk, seeds {d} | Manual, seeds {r} | "
              f"R-Walk, seeds {r} | margin on {r} | rank-sum p on {r} | Manual better on {r} |")
        print("|---|---|---|---|---|---|---|---|")
    ok = True
    for sc in scenarios:
        design = os.path.join(ROOT, "configs", "manual", sc + ".fsm")
        m_d = median_cost(args.shepherd_bin, sc, design, d)
        w_d = median_cost(args.shepherd_bin, sc, "rwalk", d)
        m_costs = costs(args.shepherd_bin, sc, design, r)
        w_costs = costs(args.shepherd_bin, sc, "rwalk", r)
        m_r, w_r = statistics.median(m_costs), statistics.median(w_costs)
        p = rank_sum_less_p(m_costs, w_costs)
        better = m_r < w_r
        ok = ok and better
        if args.markdown:
            print(f"| {sc} | {m_d:.4g} | {w_d:.4g} | {m_r:.4g} | {w_r:.4g} | {w_r - m_r:.4g} | "
                  f"{p:.2g} | {'yes' if better else 'NO'} |")
        else:
            print(f"{sc}: seeds {d}: manual {m_d:.4g} rwalk {w_d:.4g}; "
                  f"seeds {r}: manual {m_r:.4g} rwalk {w_r:.4g}, rank-sum p {p:.2g}")
        for cand in args.candidate:
            c = costs(args.shepherd_bin, sc, cand, d)
            print(f"    seeds {d}: {statistics.median(c):.4g}  (mean {statistics.mean(c):.4g})  {cand}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

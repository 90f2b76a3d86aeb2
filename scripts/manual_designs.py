#!/usr/bin/env python3
"""Median cost over seeds of shepherd controllers, per scenario (hand-design helper).

  scripts/manual_designs.py [--shepherd-bin B] [--seeds 1-20] [--scenario S ...]
        [--candidate 'FSM string' ...] [--markdown]

For each scenario: R-Walk, the shipped manual design (configs/manual/<scenario>.fsm) and
each candidate, as `shepherd simulate --seeds A-B --json` reports them. Lower cost is better.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

SCENARIOS = [f"{m}-{s}" for m in ("aggregation", "dispersion", "herding") for s in ("c1", "c2", "c3")]
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def costs(binary, scenario, shepherd, seeds):
    out = subprocess.run([binary, "simulate", "--scenario", scenario, "--seeds", seeds,
                          "--json", "--shepherd", shepherd],
                         check=True, capture_output=True, text=True).stdout
    return [json.loads(line)["cost"] for line in out.splitlines() if line.strip()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--shepherd-bin", default=os.path.join(ROOT, "build", "cli", "shepherd"))
    ap.add_argument("--seeds", default="1-20")
    ap.add_argument("--scenario", action="append")
    ap.add_argument("--candidate", action="append", default=[])
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    scenarios = args.scenario or SCENARIOS
    if args.markdown:
        print("| scenario | Manual (median cost) | R-Walk (median cost) | Manual better |")
        print("|---|---|---|---|")
    ok = True
    for sc in scenarios:
        manual = statistics.median(costs(args.shepherd_bin, sc, os.path.join(ROOT, "configs", "manual", sc + ".fsm"), args.seeds))
        rwalk = statistics.median(costs(args.shepherd_bin, sc, "rwalk", args.seeds))
        ok = ok and manual < rwalk
        if args.markdown:
            print(f"| {sc} | {manual:.4g} | {rwalk:.4g} | {'yes' if manual < rwalk else 'NO'} |")
        else:
            print(f"{sc}: manual {manual:.4g}  rwalk {rwalk:.4g}")
        for cand in args.candidate:
            c = costs(args.shepherd_bin, sc, cand, args.seeds)
            print(f"    {statistics.median(c):.4g}  (mean {statistics.mean(c):.4g})  {cand}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

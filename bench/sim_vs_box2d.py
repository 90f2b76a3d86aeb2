#!/usr/bin/env python3
"""Shepherd's herding reference episode against bare Box2D, alternating, in one run.

Each round runs sim_bench's BM_HerdingEpisode (one process, --benchmark_min_time seconds of
whole episodes) and then the bare-Box2D program (box2d_floor K EPISODES 0, built from
shared/bench/box2d_floor.cpp), and takes the ratio of their per-episode wall times: the two run
minutes apart at most, so the machine's load cancels in the ratio. Prints one line a round and
the median ratio; docs/performance.md quotes it.

Usage: bench/sim_vs_box2d.py --sim-bench build/bench/sim_bench --box2d /path/box2d_floor
           [--rounds 7] [--k 1] [--box2d-episodes 10] [--min-time 0.5]
"""
import argparse
import json
import re
import statistics
import subprocess
import sys


def sim_episode_ms(sim_bench, min_time):
    out = subprocess.run(
        [sim_bench, "--benchmark_filter=BM_HerdingEpisode$",
         f"--benchmark_min_time={min_time}", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    run = json.loads(out)["benchmarks"][0]
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[run["time_unit"]]
    return run["real_time"] * scale, run["cpu_time"] * scale


def box2d_episode_ms(box2d, k, episodes):
    out = subprocess.run([box2d, str(k), str(episodes), "0"], check=True,
                         capture_output=True, text=True).stdout
    match = re.search(r"median ([0-9.]+)", out)
    if not match:
        sys.exit(f"{box2d}: no 'median' in its output: {out.strip()}")
    return float(match.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sim-bench", required=True)
    parser.add_argument("--box2d", required=True)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--k", type=int, default=1)
    parser.add_argument("--box2d-episodes", type=int, default=10)
    parser.add_argument("--min-time", type=float, default=0.5)
    args = parser.parse_args()
    ratios, cpus = [], []
    for r in range(args.rounds):
        wall, cpu = sim_episode_ms(args.sim_bench, args.min_time)
        bare = box2d_episode_ms(args.box2d, args.k, args.box2d_episodes)
        ratios.append(wall / bare)
        cpus.append(cpu)
        print(f"round {r + 1}: shepherd {wall:.2f} ms wall ({cpu:.2f} ms CPU), "
              f"bare Box2D k={args.k} {bare:.2f} ms wall, ratio {wall / bare:.3f}", flush=True)
    print(f"median ratio {statistics.median(ratios):.3f} (min {min(ratios):.3f}, "
          f"max {max(ratios):.3f}); shepherd CPU median {statistics.median(cpus):.2f} ms")


if __name__ == "__main__":
    main()

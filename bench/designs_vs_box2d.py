#!/usr/bin/env python3
"""The designs experiments run against bare Box2D, alternating, in one run.

Each round runs design_bench (every design of docs/results/large/designs, or every N-th with
--every, one episode each on seed 1) and then the bare-Box2D program (box2d_floor 1 EPISODES 0,
built from shared/bench/box2d_floor.cpp). The ratio is design_bench's median CPU per episode
over the designed controllers (EvoCMY, Pistacchio, Manual) divided by Box2D's CPU per episode
(the child's user + system time over its episodes); the wall-clock ratio (medians) is printed
beside it. Rounds alternate so that the machine's load cancels in the ratios. Prints one line a
round and the medians over rounds; docs/performance.md quotes them.

Usage: bench/designs_vs_box2d.py --design-bench build/bench/design_bench --box2d /path/box2d_floor
           [--rounds 3] [--every 1] [--box2d-episodes 20]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys


def run_child(argv):
    """Runs argv to completion; returns (stdout, CPU seconds of the child)."""
    try:
        proc = subprocess.Popen(argv, stdout=subprocess.PIPE, text=True)
    except OSError as e:
        sys.exit(f"cannot run {argv[0]}: {e.strerror}")
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        sys.exit(f"{argv[0]} failed with exit code {proc.returncode}")
    return out, usage.ru_utime + usage.ru_stime


def designs(design_bench, every):
    out, _ = run_child([design_bench, "--every", str(every)])
    medians = {}
    for line in out.splitlines():
        m = re.match(r"(?:method )?(\S+) designs (\d+) median_cpu_ms ([0-9.]+) "
                     r"median_wall_ms ([0-9.]+)", line)
        if m:
            medians[m.group(1)] = (float(m.group(3)), float(m.group(4)))
    if "designed" not in medians:
        sys.exit(f"{design_bench}: no 'designed' line in its output")
    return medians


def box2d(box2d_floor, episodes):
    out, cpu = run_child([box2d_floor, "1", str(episodes), "0"])
    match = re.search(r"median ([0-9.]+)", out)
    if not match:
        sys.exit(f"{box2d_floor}: no 'median' in its output: {out.strip()}")
    return 1e3 * cpu / episodes, float(match.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--design-bench", required=True)
    parser.add_argument("--box2d", required=True)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--every", type=int, default=1)
    parser.add_argument("--box2d-episodes", type=int, default=20)
    args = parser.parse_args()
    if args.rounds < 1 or args.every < 1 or args.box2d_episodes < 1:
        sys.exit("--rounds, --every and --box2d-episodes must be positive")
    cpu_ratios, wall_ratios, per_method = [], [], {}
    for r in range(args.rounds):
        medians = designs(args.design_bench, args.every)
        floor_cpu, floor_wall = box2d(args.box2d, args.box2d_episodes)
        cpu, wall = medians["designed"]
        cpu_ratios.append(cpu / floor_cpu)
        wall_ratios.append(wall / floor_wall)
        methods = ", ".join(f"{m} {c:.2f} ms ({c / floor_cpu:.3f})"
                            for m, (c, _) in sorted(medians.items()) if m != "designed")
        for m, (c, _) in medians.items():
            per_method.setdefault(m, []).append(c / floor_cpu)
        print(f"round {r + 1}: designed median {cpu:.2f} ms CPU, {wall:.2f} ms wall; "
              f"Box2D {floor_cpu:.2f} ms CPU, {floor_wall:.2f} ms wall; "
              f"CPU ratio {cpu / floor_cpu:.3f}, wall ratio {wall / floor_wall:.3f}; {methods}",
              flush=True)
    print(f"median CPU ratio {statistics.median(cpu_ratios):.3f} "
          f"(min {min(cpu_ratios):.3f}, max {max(cpu_ratios):.3f}); "
          f"median wall ratio {statistics.median(wall_ratios):.3f}; by method: " +
          ", ".join(f"{m} {statistics.median(v):.3f}" for m, v in sorted(per_method.items())))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""How far each run's first updates move its policy, and how its first training episodes end.

For each run folder: over its first --updates updates (updates.csv), the median and largest
approximate KL between the policy before and after an update, and the median and largest
gradient norm (before clipping); over the training episodes that ended in its first --steps env
steps (episodes.csv), how many there were, the share that ended in a collision, their mean
length and their mean return. A fine-tuning whose first updates rewrite its source shows KL and
gradient norms far above a run from scratch's, and short episodes that end in collisions.

  bench/results/first_updates.py runs/history-ft-seed4-4m runs/history-scratch-seed4-4m
  bench/results/first_updates.py --updates 20 --steps 50000 runs/history-ft-*
"""
import argparse
import csv
import os
import statistics
import sys


def read_rows(path, columns):
    """The rows of a CSV file as dicts; exits naming the file and what to do when it is unusable."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as error:
        sys.exit(f"{path}: cannot read it ({error.strerror}): give a run folder of asl train or "
                 f"asl finetune")
    missing = [c for c in columns if rows and c not in rows[0]]
    if not rows or missing:
        sys.exit(f"{path}: " + (f"no column {', '.join(missing)}" if missing else "no rows") +
                 ": give a run folder that has trained at least one update")
    return rows


def first_updates(run, updates):
    """(updates read, KL median, KL max, gradient norm median, gradient norm max)."""
    rows = read_rows(os.path.join(run, "updates.csv"), ["update", "approx_kl", "grad_norm"])
    rows = [r for r in rows if int(r["update"]) <= updates]
    kl = [float(r["approx_kl"]) for r in rows]
    grad = [float(r["grad_norm"]) for r in rows]
    return len(rows), statistics.median(kl), max(kl), statistics.median(grad), max(grad)


def first_episodes(run, steps):
    """(episodes, collision share, mean length, mean return) of those ended by env step `steps`."""
    rows = read_rows(os.path.join(run, "episodes.csv"),
                     ["env_steps", "return", "length", "collision"])
    rows = [r for r in rows if int(r["env_steps"]) <= steps]
    if not rows:
        return 0, float("nan"), float("nan"), float("nan")
    n = len(rows)
    return (n, sum(int(r["collision"]) for r in rows) / n, sum(int(r["length"]) for r in rows) / n,
            sum(float(r["return"]) for r in rows) / n)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+", help="run folders (each with updates.csv, episodes.csv)")
    parser.add_argument("--updates", type=int, default=20,
                        help="first updates to read (default 20)")
    parser.add_argument("--steps", type=int, default=50000,
                        help="episodes that ended within this many env steps (default 50000)")
    args = parser.parse_args()
    if args.updates < 1 or args.steps < 1:
        sys.exit("--updates and --steps must be at least 1")
    rows = [(run, first_updates(run, args.updates), first_episodes(run, args.steps))
            for run in args.runs]
    print(f"| run | updates | approx. KL: median, largest | gradient norm: median, largest | "
          f"episodes in the first {args.steps:,} steps | ended in a collision | mean length "
          f"(steps) | mean return |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for run, (n, kl_median, kl_max, grad_median, grad_max), episodes_seen in rows:
        episodes, collided, length, ret = episodes_seen
        name = os.path.basename(os.path.normpath(run))
        print(f"| {name} | {n} | {kl_median:.4f}, {kl_max:.3f} | "
              f"{grad_median:.0f}, {grad_max:.0f} | {episodes} | {100 * collided:.0f} % | "
              f"{length:.0f} | {ret:.1f} |")


if __name__ == "__main__":
    main()

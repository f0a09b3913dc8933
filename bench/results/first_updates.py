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
    if not rows:
        sys.exit(f"{path}: no rows: give a run folder that has trained at least one update")
    missing = [c for c in columns if c not in rows[0]]
    if missing:
        sys.exit(f"{path}: no column {', '.join(missing)}: give a run folder written by asl train "
                 f"or asl finetune")
    return rows


def numbers(path, rows, column, kind=float):
    """The values of `column`; exits naming the file, the row and the column when one is bad."""
    values = []
    for line, row in enumerate(rows, start=2):
        try:
            values.append(kind(row[column]))
        except (TypeError, ValueError):
            sys.exit(f"{path}: line {line}: {column} is {row[column]!r}, not a number: the file is "
                     f"damaged; give the run folder as asl train or asl finetune wrote it")
    return values


def first_updates(run, updates):
    """(updates read, KL median, KL max, gradient norm median, gradient norm max)."""
    path = os.path.join(run, "updates.csv")
    rows = read_rows(path, ["update", "approx_kl", "grad_norm"])
    index = numbers(path, rows, "update", int)
    rows = [r for r, u in zip(rows, index) if u <= updates]
    kl = numbers(path, rows, "approx_kl")
    grad = numbers(path, rows, "grad_norm")
    return len(rows), statistics.median(kl), max(kl), statistics.median(grad), max(grad)


def first_episodes(run, steps):
    """(episodes, collision share, mean length, mean return) of those ended by env step `steps`."""
    path = os.path.join(run, "episodes.csv")
    rows = read_rows(path, ["env_steps", "return", "length", "collision"])
    ended = numbers(path, rows, "env_steps", int)
    rows = [r for r, s in zip(rows, ended) if s <= steps]
    if not rows:
        return 0, None, None, None
    n = len(rows)
    return (n, sum(numbers(path, rows, "collision", int)) / n,
            sum(numbers(path, rows, "length", int)) / n, sum(numbers(path, rows, "return")) / n)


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
        if episodes:
            seen = f"{100 * collided:.0f} % | {length:.0f} | {ret:.1f}"
        else:
            seen = "– | – | –"
        print(f"| {name} | {n} | {kl_median:.4f}, {kl_max:.3f} | "
              f"{grad_median:.0f}, {grad_max:.0f} | {episodes} | {seen} |")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Pools the 100-episode evaluations of several runs' kept checkpoints, step by step.

For each group of runs (e.g. every fine-tuning, and every run from scratch) and each kept
checkpoint's step count, prints how many runs have an evaluation there, how many of those are
at the level of issue 5 (mean non-collision return >= 40 with <= 10 % collision episodes),
and the median collision rate and non-collision return. One training run's collision rate
swings from one checkpoint to the next; pooled over runs it shows the trend under the noise.

Reads the files reproduce.sh's evaluate_kept_twice writes: OUT/eval100_<RUN>_checkpoint_u<N>.json.

  bench/results/pool_levels.py runs --group fine-tuned RUN... --group scratch RUN...
"""
import argparse
import statistics
import sys

from first_levels import at_level, evaluation_paths, load

STEPS_PER_BIN = 250_880  # 245 updates of 1,024 steps: the checkpoints reproduce.sh keeps


def load_run(out, run):
    """{bin: (non-collision return, collision rate)} of run's kept checkpoints (100 episodes), and
    of its last checkpoint where no kept one has that step count (a run that ended between two)."""
    evaluations = {}
    for path in evaluation_paths(out, run):
        steps, noncollision_return, collision_rate, _ = load(path)
        evaluations.setdefault(round(steps / STEPS_PER_BIN), (noncollision_return, collision_rate))
    if not evaluations:
        sys.exit(f"{out}: no eval100_{run}_checkpoint_u*.json; run the stage that evaluates {run}")
    return evaluations


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the output folder reproduce.sh wrote the evaluations to")
    parser.add_argument("--group", nargs="+", action="append", required=True,
                        metavar=("NAME", "RUN"), help="a group's name, then its runs")
    args = parser.parse_args()
    groups = []
    for group in args.group:
        if len(group) < 2:
            parser.error(f"--group {group[0]}: name the group's runs after its name")
        groups.append((group[0], [load_run(args.out, run) for run in group[1:]]))
    bins = sorted({b for _, runs in groups for run in runs for b in run})
    header = " | ".join(f"{name}: runs, at the level, median collisions, median return"
                        for name, _ in groups)
    print(f"| steps | {header} |")
    print("|---|" + "---|" * len(groups))
    for b in bins:
        cells = []
        for _, runs in groups:
            here = [run[b] for run in runs if b in run]
            if not here:
                cells.append("–")
                continue
            at_level_count = sum(1 for r, c in here if at_level(r, c))
            median_collisions = 100 * statistics.median(c for _, c in here)
            cells.append(f"{len(here)}, {at_level_count}, {median_collisions:.0f} %, "
                         f"{statistics.median(r for r, _ in here):.1f}")
        print(f"| {b * STEPS_PER_BIN / 1e6:.2f}M | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

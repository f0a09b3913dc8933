#!/usr/bin/env python3
"""How the safe checkpoints of several runs drive: turning, circling and speed, pooled.

For each group of runs (e.g. every fine-tuning, and every run from scratch), splits the kept
checkpoints from --from-steps on by their collision rate on the 100 episodes (at most 10 %,
the level's bound, or more) and prints for each side the number of checkpoints and their mean
|ω|, simple rotations per episode (the detector of eq. (2)), speed and non-collision return. A
policy can keep its collisions down by turning on the spot; this shows whether the safe
checkpoints do.

Reads the files reproduce.sh's evaluate_kept_twice writes: OUT/eval100_<RUN>_checkpoint_u<N>.json.

  bench/results/safe_turning.py runs --group fine-tuned RUN... --group scratch RUN...
"""
import argparse
import json
import re
import sys

from first_levels import LEVEL_COLLISION_RATE, evaluation_paths

FIELDS = ("mean_abs_omega_radps", "mean_simple_rotations", "mean_speed_mps",
          "mean_noncollision_return")


def load_kept(out, run, from_steps):
    """[(collision rate, {field: value})] of run's kept checkpoints from from_steps on."""
    rows = []
    for path in evaluation_paths(out, run):
        if not re.search(r"_checkpoint_u\d+\.json$", path):
            continue  # the last checkpoint repeats a kept one or falls between two
        try:
            with open(path) as f:
                data = json.load(f)
            steps = data["policy_trained"]["env_steps"]
            row = (data["collision_rate"], {field: data[field] for field in FIELDS})
        except (OSError, ValueError, KeyError, TypeError) as error:
            sys.exit(f"{path}: not an `asl eval --json` result with {', '.join(FIELDS)} "
                     f"({error}); evaluate it again with this build's asl")
        if steps >= from_steps:
            rows.append(row)
    if not rows:
        sys.exit(f"{out}: no eval100_{run}_checkpoint_u*.json from {from_steps} steps on; run the "
                 f"stage that evaluates {run}")
    return rows


def summary(rows):
    means = {field: sum(values[field] for _, values in rows) / len(rows) for field in FIELDS}
    return (f"{len(rows)} | {means['mean_abs_omega_radps']:.2f} | "
            f"{means['mean_simple_rotations']:.2f} | {means['mean_speed_mps']:.2f} | "
            f"{means['mean_noncollision_return']:.1f}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the output folder reproduce.sh wrote the evaluations to")
    parser.add_argument("--group", nargs="+", action="append", required=True,
                        metavar=("NAME", "RUN"), help="a group's name, then its runs")
    parser.add_argument("--from-steps", type=int, default=490 * 1024,
                        help="leave out checkpoints before this many env steps (default 0.50M: "
                             "the kept checkpoint of update 490)")
    args = parser.parse_args()
    for group in args.group:
        if len(group) < 2:
            parser.error(f"--group {group[0]}: give the group's name, then at least one run")
    groups = [(name, [row for run in runs for row in load_kept(args.out, run, args.from_steps)])
              for name, *runs in args.group]
    print("| group | collisions on the 100 | checkpoints | mean \\|ω\\| (rad/s) | simple rotations "
          "per episode | speed (m/s) | non-collision return |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for name, rows in groups:
        safe = [row for row in rows if row[0] <= LEVEL_COLLISION_RATE]
        unsafe = [row for row in rows if row[0] > LEVEL_COLLISION_RATE]
        for label, part in ((f"≤ {LEVEL_COLLISION_RATE:.0%}", safe),
                            (f"> {LEVEL_COLLISION_RATE:.0%}", unsafe)):
            print(f"| {name} | {label} | " + (summary(part) if part else "0 | – | – | – | –") + " |")


if __name__ == "__main__":
    main()

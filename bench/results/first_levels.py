#!/usr/bin/env python3
"""Where each run's kept checkpoints first reach issue 5's level, on every evaluation.

The level: a mean non-collision return >= 40 with <= 10 % collision episodes. For each run,
prints the first evaluated checkpoint at the level on the 100 episodes of seed 3000, on the 20
of seed 1000, and on each 20 of the 100 (episodes 1-20, 21-40, 41-60, 61-80 and 81-100): with
the 20 of seed 1000, six draws of the issue's 20-episode evaluation. Where a run never gets
there, "not by" the last checkpoint evaluated. With --pair,
also how many times sooner a fine-tuning gets there than a run from scratch, draw by draw
(issue 5's target: at least 2).

Reads the files reproduce.sh's evaluate_kept_twice writes: OUT/eval100_<RUN>_checkpoint*.json
(100 episodes) and OUT/eval_<RUN>_checkpoint*.json (20 episodes); a checkpoint counts only
where both exist.

  bench/results/first_levels.py runs history-ft-4m history-scratch-4m
  bench/results/first_levels.py runs --pair history-ft-4m history-scratch-4m
"""
import argparse
import glob
import json
import os
import re
import sys

LEVEL_RETURN = 40.0  # mean non-collision return of issue 5's level
LEVEL_COLLISION_RATE = 0.10  # largest fraction of collision episodes at the level
DRAW_SIZE = 20  # episodes per draw: the evaluation
# the 100 episodes of seed 3000, the 20 of seed 1000 (the first draw of 20), then the other five
# draws: the 100 in order, 20 at a time
EVALUATIONS = ["100 episodes", "20 episodes"] + [
    f"episodes {k * DRAW_SIZE + 1}–{(k + 1) * DRAW_SIZE} of the 100" for k in range(5)]


def at_level(noncollision_return, collision_rate):
    return noncollision_return >= LEVEL_RETURN and collision_rate <= LEVEL_COLLISION_RATE


def draw_at_level(episodes):
    """Whether a list of `asl eval --json` episodes is at the level."""
    kept = [e for e in episodes if not e["collision"]]
    collision_rate = 1 - len(kept) / len(episodes)
    noncollision_return = sum(e["return"] for e in kept) / len(kept) if kept else 0.0
    return at_level(noncollision_return, collision_rate)


def evaluation_paths(out, run):
    """The 100-episode evaluations of run's kept checkpoints, then of its last checkpoint."""
    prefix = os.path.join(glob.escape(out), f"eval100_{glob.escape(run)}_checkpoint")
    kept = [p for p in glob.glob(prefix + "_u*.json") if re.search(r"_checkpoint_u\d+\.json$", p)]
    return kept + glob.glob(prefix + ".json")


def load(path):
    """(env steps, non-collision return, collision rate, episodes) of an `asl eval --json` file."""
    try:
        with open(path) as f:
            data = json.load(f)
        return (data["policy_trained"]["env_steps"], data["mean_noncollision_return"],
                data["collision_rate"], data["episodes"])
    except (OSError, ValueError, KeyError, TypeError) as error:
        sys.exit(f"{path}: not an `asl eval --json` result ({error}); evaluate it again")


def load_run(out, run):
    """[(env steps, [at the level on each of EVALUATIONS])] of run's evaluated checkpoints, in
    order of steps."""
    checkpoints = []
    for path100 in evaluation_paths(out, run):
        path20 = os.path.join(out, os.path.basename(path100).replace("eval100_", "eval_", 1))
        if not os.path.exists(path20):
            continue
        steps, return100, rate100, episodes100 = load(path100)
        steps20, return20, rate20, episodes20 = load(path20)
        if steps20 != steps or len(episodes100) != 5 * DRAW_SIZE or len(episodes20) != DRAW_SIZE:
            sys.exit(f"{path100}, {path20}: not 100 and 20 episodes of one checkpoint; evaluate "
                     f"them again with reproduce.sh's evaluate_twice")
        levels = [at_level(return100, rate100), at_level(return20, rate20)]
        levels += [draw_at_level(episodes100[k * DRAW_SIZE:(k + 1) * DRAW_SIZE]) for k in range(5)]
        checkpoints.append((steps, levels))
    if not checkpoints:
        sys.exit(f"{out}: no eval100_{run}_checkpoint*.json with its eval_ twin; run the stage "
                 f"that evaluates {run}")
    # a run's last checkpoint can share its step count with a kept one: count it once
    return sorted(dict(checkpoints).items())


def first_levels(checkpoints):
    """The first step count at the level on each evaluation, None where there is none."""
    return [next((steps for steps, levels in checkpoints if levels[k]), None)
            for k in range(len(EVALUATIONS))]


def millions(steps):
    return f"{steps / 1e6:.2f}M"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the output folder reproduce.sh wrote the evaluations to")
    parser.add_argument("runs", nargs="*", help="runs to list")
    parser.add_argument("--pair", nargs=2, action="append", default=[],
                        metavar=("FINE_TUNED", "SCRATCH"),
                        help="a fine-tuning and its run from scratch: list both, and the ratio")
    args = parser.parse_args()
    names = list(dict.fromkeys(args.runs + [run for pair in args.pair for run in pair]))
    if not names:
        parser.error("name at least one run, or a --pair")
    runs = {name: load_run(args.out, name) for name in names}
    firsts = {name: first_levels(checkpoints) for name, checkpoints in runs.items()}
    print("| run | last evaluated | " + " | ".join(EVALUATIONS) + " |")
    print("|---|---|" + "---:|" * len(EVALUATIONS))
    for name in names:
        last = millions(runs[name][-1][0])
        cells = [millions(f) if f else f"not by {last}" for f in firsts[name]]
        print(f"| {name} | {last} | " + " | ".join(cells) + " |")
    for fine_tuned, scratch in args.pair:
        cells = []
        for ft_first, scratch_first in zip(firsts[fine_tuned], firsts[scratch]):
            if ft_first is None:
                cells.append("fine-tuning not there")
            elif scratch_first is None:
                last = runs[scratch][-1][0]
                cells.append(f"> {last / ft_first:.1f} times")
            else:
                cells.append(f"{scratch_first / ft_first:.1f} times")
        print(f"| {fine_tuned} against {scratch}: how many times sooner (the steps from scratch "
              f"over the fine-tuning's) | | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

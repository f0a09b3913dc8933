#!/usr/bin/env python3
"""What the collisions of several runs' 100-episode evaluations hit, and from where.

For each group of runs, over the kept checkpoints from --from-steps on: the episodes, how many
ended in a collision, the share of those collisions with a moving obstacle (`asl eval` names
them "NAME (moving)"), and where on the robot they were hit (`asl eval`'s
collision_bearing_deg: 0 straight ahead, +-180 from behind): inside the camera's horizontal
field of view (|bearing| <= half of it, from the evaluation's env), on the side (up to 90
degrees) or from behind. A hit from outside the field of view is one the policy could not see
in its last image. The last column is the share of all episodes that a moving obstacle ended
by hitting the robot from outside its camera's view.

Reads the files reproduce.sh's evaluate_kept_twice writes: OUT/eval100_<RUN>_checkpoint_u<N>.json.

  bench/results/collision_bearings.py runs --from-steps 1000000 --group fine-tuned RUN... --group scratch RUN...
"""
import argparse
import glob
import json
import os
import re
import sys


def load_collisions(out, run, from_steps):
    """(episodes, [(collided_with is moving, |bearing|, half field of view)]) of run's kept
    checkpoints trained for at least from_steps."""
    prefix = os.path.join(glob.escape(out), f"eval100_{glob.escape(run)}_checkpoint")
    paths = [p for p in glob.glob(prefix + "_u*.json") if re.search(r"_checkpoint_u\d+\.json$", p)]
    if not paths:
        sys.exit(f"{out}: no eval100_{run}_checkpoint_u*.json; run the stage that evaluates {run}")
    episodes, collisions = 0, []
    for path in paths:
        try:
            with open(path) as f:
                data = json.load(f)
            if data["policy_trained"]["env_steps"] < from_steps:
                continue
            half_fov = data["env"]["camera_horizontal_fov_deg"] / 2
            for episode in data["episodes"]:
                episodes += 1
                if episode["collision"]:
                    bearing = episode.get("collision_bearing_deg")
                    collisions.append((episode.get("collided_with", "").endswith(" (moving)"),
                                       None if bearing is None else abs(bearing), half_fov))
        except (OSError, ValueError, KeyError, TypeError) as error:
            sys.exit(f"{path}: not an `asl eval --json` result ({error}); evaluate it again")
    return episodes, collisions


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out", help="the output folder reproduce.sh wrote the evaluations to")
    parser.add_argument("--from-steps", type=float, default=0,
                        help="only checkpoints trained for at least this many steps")
    parser.add_argument("--group", nargs="+", action="append", required=True,
                        metavar=("NAME", "RUN"), help="a group's name, then its runs")
    args = parser.parse_args()
    print("| group | episodes | collisions | with a moving obstacle | hit in the camera's view "
          "| on the side (to 90°) | from behind | bearing unknown "
          "| episodes ended by a moving obstacle from outside the view |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for group in args.group:
        if len(group) < 2:
            parser.error(f"--group {group[0]}: name the group's runs after its name")
        episodes, collisions = 0, []
        for run in group[1:]:
            e, c = load_collisions(args.out, run, args.from_steps)
            episodes += e
            collisions += c
        if episodes == 0:
            sys.exit(f"--group {group[0]}: no evaluation from {args.from_steps:.0f} steps on")
        n = len(collisions)
        share = (lambda count: f"{100 * count / n:.0f} %") if n else (lambda count: "–")
        known = [(b, h) for _, b, h in collisions if b is not None]
        unseen_moving = sum(1 for m, b, h in collisions if m and b is not None and b > h)
        print(f"| {group[0]} | {episodes} | {n} ({100 * n / episodes:.1f} %) "
              f"| {share(sum(1 for m, _, _ in collisions if m))} "
              f"| {share(sum(1 for b, h in known if b <= h))} "
              f"| {share(sum(1 for b, h in known if h < b <= 90))} "
              f"| {share(sum(1 for b, _ in known if b > 90))} "
              f"| {share(n - len(known))} "
              f"| {100 * unseen_moving / episodes:.1f} % |")


if __name__ == "__main__":
    main()

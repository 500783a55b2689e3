#!/usr/bin/python3
"""The paper's random-rollout table (Table "latent_random_rollout_stats") for every level of a
pyramid: runs `mpyr probe sample --pyramid DIR --level L --rollouts N --seconds S --json` per level
(latents drawn from each level's prior at its boundaries, decoded through the frozen hierarchy, no
reference, no termination, seeded reference-state starts) and prints a Markdown table beside the
paper's rows.

usage: scripts/prior_rollout_table.py [PYRAMID_DIR (assets/models/pyramid)] [--rollouts 256]
       [--seconds 10] [--threads T] [--mpyr PATH (build/release/bin/mpyr)]
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys

PAPER = {  # Table latent_random_rollout_stats: path m (mean, std), speed m/s, action delta, min root m, falls
    1: ("4.32 +- 1.62", 0.433, 0.377, 0.343, "158/256"),
    2: ("1.69 +- 1.52", 0.170, 0.098, 0.822, "13/256"),
    3: ("1.67 +- 1.44", 0.168, 0.085, 0.867, "2/256"),
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("pyramid", nargs="?", default="assets/models/pyramid", type=pathlib.Path)
    parser.add_argument("--rollouts", type=int, default=256)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--mpyr", default="build/release/bin/mpyr")
    args = parser.parse_args()
    levels = [l for l in (1, 2, 3) if (args.pyramid / f"level{l}.manifest.json").exists()]
    if not levels:
        sys.exit(f"{args.pyramid}: no exported level (level<L>.manifest.json)")
    # "min root" is the mean over rollouts of each rollout's lowest root height (the paper's z1
    # row, 158 of 256 falls below 0.15 m with a min root of 0.343 m, can only be that); the lowest
    # over all rollouts is the last column
    print("| level | rollouts | XY path m | mean speed m/s | action delta | min root m | falls (root < 0.15 m, or diverged) | diverged | lowest root m | paper (path / speed / delta / min root / falls) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for level in levels:
        command = [args.mpyr, "probe", "sample", "--pyramid", str(args.pyramid), "--level", str(level),
                   "--rollouts", str(args.rollouts), "--seconds", str(args.seconds), "--json",
                   "--threads", str(args.threads)]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            sys.exit(f"{' '.join(command)}: exit {result.returncode}\n{result.stderr}")
        r = json.loads(result.stdout.strip().splitlines()[-1])
        paper = PAPER[level]
        print(f"| z{level} | {r['rollouts']} | {r['path_mean_m']:.2f} +- {r['path_std_m']:.2f} | "
              f"{r['speed_mean_m_s']:.3f} | {r['action_delta']:.3f} | {r['min_root_height_mean_m']:.3f} | "
              f"{r['falls']} / {r['rollouts']} | {r['diverged']} | {r['min_root_height_m']:.3f} | "
              f"{paper[0]} / {paper[1]} / {paper[2]} / {paper[3]} / {paper[4]} |")


if __name__ == "__main__":
    main()

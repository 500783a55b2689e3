#!/usr/bin/python3
"""Plots a training run's log.jsonl (mpyr train teacher / train stand): mean reward, mean episode
length and the share of episodes that ended without failing, over environment steps.

usage: scripts/plot_training.py RUN_DIR [--out FILE.png] [--title TEXT]
Needs Debian's python3-matplotlib (installed by scripts/setup.sh).
"""
import argparse
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_log(path):
    rows = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError as error:
            sys.exit(f"{path}:{number}: not a JSON object ({error.msg})")
    if not rows:
        sys.exit(f"{path}: no iterations logged yet")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--title", default=None)
    args = parser.parse_args()
    rows = read_log(args.run / "log.jsonl")
    steps, total = [], 0.0
    for row in rows:  # older logs have no running total
        total = row.get("total_env_steps", total + row["env_steps"])
        steps.append(total / 1e6)
    series = [
        ("mean reward per step", "mean_reward"),
        ("mean episode length (control steps)", "mean_episode_length"),
        ("episodes ended without failing", "success_rate"),
    ]
    figure, axes = plt.subplots(len(series), 1, figsize=(7, 7.5), sharex=True)
    for axis, (label, key) in zip(axes, series):
        axis.plot(steps, [row.get(key, float("nan")) for row in rows], linewidth=1.0)
        axis.set_ylabel(label, fontsize=8)
        axis.grid(alpha=0.3)
    axes[-1].set_xlabel("environment steps (millions)")
    wall = rows[-1].get("wall_s")
    title = args.title or f"{args.run.name}: {len(rows)} iterations" + (f", {wall / 3600:.2f} h" if wall else "")
    axes[0].set_title(title, fontsize=10)
    figure.tight_layout()
    out = args.out or args.run / "curves.png"
    figure.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()

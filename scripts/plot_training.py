#!/usr/bin/python3
"""Plots a training run's log.jsonl (mpyr train teacher / train stand): mean reward, mean episode
length and the share of episodes that ended without failing, over environment steps; and, when the
run has an eval.jsonl (train teacher --eval-every), the tracking evaluation's success rate under
both failure rules.

usage: scripts/plot_training.py RUN_DIR [--out FILE.png] [--title TEXT]
Needs Debian's python3-matplotlib (installed by scripts/setup.sh).
"""
import argparse
import pathlib

import matplotlib

from jsonl import read_jsonl

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path)
    parser.add_argument("--title", default=None)
    args = parser.parse_args()
    rows = read_jsonl(args.run / "log.jsonl")
    steps, total = [], 0.0
    for row in rows:  # older logs have no running total
        total = row.get("total_env_steps", total + row["env_steps"])
        steps.append(total / 1e6)
    series = [
        ("mean reward per step", "mean_reward"),
        ("mean episode length (control steps)", "mean_episode_length"),
        ("episodes ended without failing", "success_rate"),
    ]
    evals = read_jsonl(args.run / "eval.jsonl", required=False)
    panels = len(series) + (1 if evals else 0)
    figure, axes = plt.subplots(panels, 1, figsize=(7, 2.5 * panels), sharex=True)
    for axis, (label, key) in zip(axes, series):
        axis.plot(steps, [row.get(key, float("nan")) for row in rows], linewidth=1.0)
        axis.set_ylabel(label, fontsize=8)
        axis.grid(alpha=0.3)
    if evals:
        axis = axes[-1]
        eval_steps = [row["total_env_steps"] / 1e6 for row in evals]
        for rule, label in (("phc", "PHC rule (mean > 0.5 m)"), ("strict", "strict (any body > 0.25 m)")):
            axis.plot(eval_steps, [row[rule]["success_rate"] for row in evals], marker=".", markersize=3,
                      linewidth=0.8, label=label)
        axis.set_ylabel("evaluation: clips tracked to the end", fontsize=8)
        axis.set_ylim(-0.02, 1.02)
        axis.legend(fontsize=7, loc="upper left")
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

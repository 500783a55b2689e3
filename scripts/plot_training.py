#!/usr/bin/python3
"""Plots a training run's log.jsonl (mpyr train teacher / train stand): mean reward, mean episode
length and the share of episodes that ended without failing, over environment steps; and, when the
run has an eval.jsonl (train teacher --eval-every), the tracking evaluation's success rate under
both failure rules and its E_g-mpjpe, for the training clips and, when the run holds clips out
(eval.jsonl's "phc_held_out"), for the held-out clips (dashed).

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
    panels = len(series) + (2 if evals else 0)
    figure, axes = plt.subplots(panels, 1, figsize=(7, 2.5 * panels), sharex=True)
    for axis, (label, key) in zip(axes, series):
        axis.plot(steps, [row.get(key, float("nan")) for row in rows], linewidth=1.0)
        axis.set_ylabel(label, fontsize=8)
        axis.grid(alpha=0.3)
    if evals:
        success_axis, error_axis = axes[-2], axes[-1]
        eval_steps = [row["total_env_steps"] / 1e6 for row in evals]
        held_out = "phc_held_out" in evals[-1]
        rows_of = [("", "training clips" if held_out else "")] + ([("_held_out", "held-out clips")] if held_out else [])
        for suffix, part in rows_of:
            style = "--" if suffix else "-"
            for rule, label in (("phc", "PHC rule (mean > 0.5 m)"), ("strict", "strict (any body > 0.25 m)")):
                key = rule + suffix
                values = [row[key]["success_rate"] if key in row else float("nan") for row in evals]
                success_axis.plot(eval_steps, values, style, marker=".", markersize=3, linewidth=0.8,
                                  label=f"{label}{', ' + part if part else ''}")
            key = "phc" + suffix
            error_axis.plot(eval_steps, [row[key]["g_mpjpe_mm"] if key in row else float("nan") for row in evals],
                            style, marker=".", markersize=3, linewidth=0.8, label=part or "all clips")
        success_axis.set_ylabel("evaluation: clips tracked to the end", fontsize=8)
        success_axis.set_ylim(-0.02, 1.02)
        success_axis.legend(fontsize=7, loc="lower right")
        success_axis.grid(alpha=0.3)
        error_axis.set_ylabel("evaluation: E_g-mpjpe (mm, PHC rule)", fontsize=8)
        error_axis.legend(fontsize=7, loc="upper right")
        error_axis.grid(alpha=0.3)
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

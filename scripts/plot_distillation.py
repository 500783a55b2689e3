#!/usr/bin/python3
"""Plots pyramid distillation runs (mpyr train pyramid): the action (or child-latent)
reconstruction error, KL and AR(1) terms, the tracking reward and episode length of the student's
own rollouts over environment steps, and the periodic tracking evaluation (success under both
failure rules, E_g-mpjpe) with the teacher's figures as reference lines when given.

usage: scripts/plot_distillation.py RUN[=LABEL] ... [--out FILE.png] [--teacher MANIFEST.json]
RUN is a run directory (its log.jsonl and eval.jsonl) or an exported level's log
(assets/models/pyramid/level2.log.jsonl, with level2.evals.jsonl beside it).
       [--early FRACTION (also plot the first FRACTION of the steps in a second figure)]
       [--same-budget (cut every run at the shortest run's last env-step, and print each run's
        values at the early fraction and at that budget)]
Needs Debian's python3-matplotlib (installed by scripts/setup.sh).
"""
import argparse
import json
import pathlib

import matplotlib

from jsonl import read_jsonl

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402




def plot(runs, teacher, out, max_steps=None, title=None):
    panels = [
        ("reconstruction error (L2 norm)", lambda r: r["reconstruction"], "log"),
        ("KL(q || p) per row", lambda r: r["kl"], "log"),
        ("student rollouts: mean tracking reward", lambda r: r["mean_reward"], None),
        ("student rollouts: mean episode length", lambda r: r["mean_episode_length"], None),
        ("evaluation: clips tracked (PHC rule)", None, None),
        ("evaluation: E_g-mpjpe (mm)", None, None),
    ]
    figure, axes = plt.subplots(len(panels), 1, figsize=(7, 2.1 * len(panels)), sharex=True)
    for label, rows, evals in runs:
        steps = [r["total_env_steps"] / 1e6 for r in rows]
        keep = [i for i, s in enumerate(steps) if max_steps is None or s <= max_steps]
        for axis, (name, value, scale) in zip(axes[:4], panels[:4]):
            axis.plot([steps[i] for i in keep], [value(rows[i]) for i in keep], linewidth=0.9, label=label)
            if scale:
                axis.set_yscale(scale)
        ev = [e for e in evals if max_steps is None or e["total_env_steps"] / 1e6 <= max_steps]
        es = [e["total_env_steps"] / 1e6 for e in ev]
        axes[4].plot(es, [e["phc"]["success_rate"] for e in ev], marker=".", markersize=3, linewidth=0.8,
                     label=f"{label} (PHC rule)")
        axes[4].plot(es, [e["strict"]["success_rate"] for e in ev], marker=".", markersize=3, linewidth=0.8,
                     linestyle="--", label=f"{label} (strict 0.25 m)")
        axes[5].plot(es, [e["phc"]["g_mpjpe_mm"] for e in ev], marker=".", markersize=3, linewidth=0.8, label=label)
    if teacher:
        overall = teacher["eval"]["overall"]
        axes[4].axhline(overall["success_rate"], color="gray", linewidth=0.8, linestyle=":", label="teacher")
        axes[5].axhline(overall["g_mpjpe_mm"], color="gray", linewidth=0.8, linestyle=":", label="teacher")
    axes[4].set_ylim(-0.02, 1.02)
    for axis, (name, _, _) in zip(axes, panels):
        axis.set_ylabel(name, fontsize=7)
        axis.grid(alpha=0.3)
        axis.legend(fontsize=6, loc="best")
    axes[-1].set_xlabel("environment steps (millions)")
    axes[0].set_title(title or "pyramid distillation", fontsize=10)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("distillation.png"))
    parser.add_argument("--teacher", type=pathlib.Path)
    parser.add_argument("--early", type=float, default=None)
    parser.add_argument("--title", default=None)
    parser.add_argument("--same-budget", action="store_true")
    args = parser.parse_args()
    runs = []
    for spec in args.runs:
        directory, _, label = spec.partition("=")
        path = pathlib.Path(directory)
        if path.name.endswith(".log.jsonl"):
            name = path.name[: -len(".log.jsonl")]
            log, evals = path, path.with_name(name + ".evals.jsonl")
        else:
            name, log, evals = path.name, path / "log.jsonl", path / "eval.jsonl"
        runs.append((label or name, read_jsonl(log), read_jsonl(evals, False)))
    teacher = json.loads(args.teacher.read_text()) if args.teacher else None
    last = min(r[1][-1]["total_env_steps"] for r in runs) / 1e6
    budget = last if args.same_budget else None
    title = args.title
    if budget is not None:
        title = (title or "pyramid distillation") + f" (each run's first {budget:.1f} M env-steps)"
        print_budget_table(runs, budget, args.early)
    plot(runs, teacher, args.out, max_steps=budget, title=title)
    if args.early:
        early = args.out.with_name(args.out.stem + "_early" + args.out.suffix)
        plot(runs, teacher, early, max_steps=args.early * last,
             title=(args.title or "pyramid distillation") + f" (first {args.early:.0%} of the steps)")


def at_budget(rows, steps_m):
    """The last row at or below steps_m million env-steps (None when the run starts later)."""
    kept = [r for r in rows if r["total_env_steps"] / 1e6 <= steps_m + 1e-9]
    return kept[-1] if kept else None


def print_budget_table(runs, budget, early):
    points = ([("early", early * budget)] if early else []) + [("final", budget)]
    print("| run | point | env-steps (M) | updates | reconstruction | mean reward | episode length | "
          "PHC Succ | strict Succ | E_g-mpjpe mm |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for label, rows, evals in runs:
        for name, steps in points:
            row = at_budget(rows, steps)
            ev = at_budget(evals, steps)
            if row is None:
                continue
            evaluation = (f"{ev['phc']['success_rate']:.0%} | {ev['strict']['success_rate']:.0%} | "
                          f"{ev['phc']['g_mpjpe_mm']:.1f}") if ev else "- | - | -"
            print(f"| {label} | {name} | {row['total_env_steps'] / 1e6:.1f} | {row['iteration']} | "
                  f"{row['reconstruction']:.3f} | {row['mean_reward']:.3f} | {row['mean_episode_length']:.1f} | "
                  f"{evaluation} |")


if __name__ == "__main__":
    main()

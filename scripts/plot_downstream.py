#!/usr/bin/python3
"""Plots the fixed-interface experiment (scripts/downstream_matrix.sh): per task, the evaluation
return of each interface over environment steps, the mean over seeds with a 95 % confidence band
(Student's t over the seeds), the paper's Figure "main_results" c with error bars; and prints the
table of early return (mean of the evaluations in the first fifth of the budget) and final return
(the last evaluation), mean +- std over seeds, as Markdown (and --json).

With --selection FILE.png, also the Mixture of Interfaces cells' horizon choices over training
(the shares of H = 1, 5, 10 among each rollout's decisions and their mean, averaged over seeds:
the paper's Figure "selection"), from the cells' log.jsonl.

usage: scripts/plot_downstream.py RESULTS_DIR [--out FILE.png] [--json FILE.json] [--selection FILE.png]
RESULTS_DIR holds one directory per cell (<task>_<interface>_s<seed>) with task.txt and eval.jsonl.
Needs Debian's python3-matplotlib (installed by scripts/setup.sh).
"""
import argparse
import json
import math
import pathlib
import statistics
import sys

import matplotlib

from jsonl import read_jsonl

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

INTERFACES = ["raw", "z1", "z2", "z3", "moi", "residual"]
HORIZONS = {1: 1, 2: 5, 3: 10}  # the pyramid levels' H_l
# two-sided 95 % Student t quantiles by degrees of freedom
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def read_choice(path):
    choice = {}
    for line in path.read_text().splitlines():
        if "=" in line:
            key, value = (part.strip() for part in line.split("=", 1))
            choice[key] = value.strip('"')  # TOML strings (task.txt since the TOML configs) or bare words
    if "task" not in choice or "interface" not in choice:
        sys.exit(f"{path}: needs task and interface")
    return choice


def cells(results):
    groups = {}
    for cell in sorted(results.iterdir()):
        if not (cell / "eval.jsonl").exists():
            continue
        choice = read_choice(cell / "task.txt")
        evals = read_jsonl(cell / "eval.jsonl")
        curve = [(e["total_env_steps"], e["task"]["mean_return"]) for e in evals]
        groups.setdefault((choice["task"], choice["interface"]), []).append((cell.name, curve))
    if not groups:
        sys.exit(f"{results}: no cells with eval.jsonl")
    return groups


def band(values):
    n = len(values)
    mean = statistics.fmean(values)
    if n < 2:
        return mean, 0.0
    return mean, T95.get(n - 1, 1.96) * statistics.stdev(values) / math.sqrt(n)


def summary(curves):
    """Early and final return per seed, over the seeds' common evaluation steps."""
    budget = min(curve[-1][0] for _, curve in curves)
    early = [statistics.fmean([r for s, r in curve if s <= budget / 5] or [curve[0][1]]) for _, curve in curves]
    final = [[r for s, r in curve if s <= budget][-1] for _, curve in curves]
    return budget, early, final


def plot_selection(results, path):
    """Shares of each horizon and the mean horizon of MoI cells, per task, over env steps."""
    series = {}
    for cell in sorted(results.iterdir()):
        if not (cell / "log.jsonl").exists():
            continue
        choice = read_choice(cell / "task.txt")
        if choice["interface"] != "moi":
            continue
        rows = [r for r in read_jsonl(cell / "log.jsonl") if "selected_level1" in r]
        series.setdefault(choice["task"], []).append(rows)
    if not series:
        print(f"{results}: no Mixture of Interfaces cells with selection logs; {path} not written")
        return
    figure, axes = plt.subplots(1, len(series), figsize=(5 * len(series), 3.4), squeeze=False)
    for axis, task in zip(axes[0], sorted(series)):
        runs = series[task]
        length = min(len(rows) for rows in runs)
        x = [runs[0][i]["total_env_steps"] / 1e6 for i in range(length)]
        for level, horizon in HORIZONS.items():
            share = [statistics.fmean(rows[i][f"selected_level{level}"] for rows in runs) for i in range(length)]
            axis.plot(x, share, linewidth=1.0, label=f"H = {horizon}")
        mean_h = [statistics.fmean(sum(rows[i][f"selected_level{l}"] * h for l, h in HORIZONS.items())
                                   for rows in runs) / 10.0 for i in range(length)]
        axis.plot(x, mean_h, "k--", linewidth=1.0, label="mean H / 10")
        axis.set_title(f"{task} ({len(runs)} seeds)", fontsize=10)
        axis.set_xlabel("environment steps (millions)")
        axis.set_ylabel("share of decisions")
        axis.set_ylim(0, 1)
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    print(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=pathlib.Path)
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("downstream.png"))
    parser.add_argument("--json", type=pathlib.Path)
    parser.add_argument("--selection", type=pathlib.Path)
    args = parser.parse_args()
    if args.selection:
        plot_selection(args.results, args.selection)
    groups = cells(args.results)
    tasks = sorted({task for task, _ in groups})
    figure, axes = plt.subplots(1, len(tasks), figsize=(5 * len(tasks), 3.6), squeeze=False)
    rows, table = [], {}
    for axis, task in zip(axes[0], tasks):
        for interface in [i for i in INTERFACES if (task, i) in groups]:
            curves = groups[(task, interface)]
            steps = sorted(set.intersection(*[{s for s, _ in curve} for _, curve in curves]))
            means, halves = zip(*[band([dict(curve)[s] for _, curve in curves]) for s in steps])
            x = [s / 1e6 for s in steps]
            axis.plot(x, means, linewidth=1.0, label=f"{interface} ({len(curves)} seeds)")
            axis.fill_between(x, [m - h for m, h in zip(means, halves)], [m + h for m, h in zip(means, halves)],
                              alpha=0.2)
            budget, early, final = summary(curves)
            spread = lambda v: (statistics.fmean(v), statistics.stdev(v) if len(v) > 1 else 0.0)  # noqa: E731
            table[f"{task}/{interface}"] = {"seeds": len(curves), "budget_env_steps": budget,
                                            "early": spread(early), "final": spread(final)}
            rows.append(f"| {task} | {interface} | {len(curves)} | {budget / 1e6:.1f} M | "
                        f"{spread(early)[0]:.1f} +- {spread(early)[1]:.1f} | "
                        f"{spread(final)[0]:.1f} +- {spread(final)[1]:.1f} |")
        axis.set_title(task, fontsize=10)
        axis.set_xlabel("environment steps (millions)")
        axis.set_ylabel("evaluation return (300-step episodes)")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7)
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    print(args.out)
    print("| task | interface | seeds | budget | early return | final return |")
    print("|---|---|---|---|---|---|")
    print("\n".join(rows))
    if args.json:
        args.json.write_text(json.dumps(table, indent=2) + "\n")


if __name__ == "__main__":
    main()

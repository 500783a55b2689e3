#!/usr/bin/python3
"""Prints the paper's tracking table (Table "amass_train_tracking_z_scratch") for the exported
pyramid levels as Markdown: rows scratch (the teacher, evaluated at export time on the same
machine) and z1, z2, z3 (each level's encoder mean as the tracking latent controller, PHC's
failure rule), columns Succ, E_g-mpjpe, E_g-rot, E_l-rot, J_norm, beside the paper's figures;
one table over all clips, and one for the training and one for the held-out clips when the
exports have that split; with --clips also the per-clip figures of each level.

usage: scripts/pyramid_table.py [MODEL_DIR (assets/models/pyramid)] [--clips]
"""
import json
import pathlib
import sys

PAPER = {  # Table amass_train_tracking_z_scratch (AMASS-Train)
    "scratch": (94.3, 58.4, 13.6, 10.8, 675.3),
    "z1": (96.1, 68.6, 17.5, 15.2, 499.4),
    "z2": (92.0, 90.5, 19.4, 15.7, 350.1),
    "z3": (81.0, 181.0, 23.8, 16.5, 229.2),
}


def row(name, overall, paper):
    ours = (f"{100 * overall['success_rate']:.0f} % | {overall['g_mpjpe_mm']:.1f} | {overall['g_rot_deg']:.1f} | "
            f"{overall['l_rot_deg']:.1f} | {overall['j_norm']:.1f}")
    theirs = f"{paper[0]} % / {paper[1]} / {paper[2]} / {paper[3]} / {paper[4]}"
    return f"| {name} | {ours} | {theirs} |"


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    model = pathlib.Path(args[0] if args else "assets/models/pyramid")
    manifests = {}
    for level in (1, 2, 3):
        path = model / f"level{level}.manifest.json"
        if path.exists():
            try:
                manifests[level] = json.loads(path.read_text())
            except json.JSONDecodeError as error:
                sys.exit(f"{path}: not JSON ({error})")
    if not manifests:
        sys.exit(f"{model}: no level<L>.manifest.json (mpyr export pyramid)")
    first = manifests[min(manifests)]
    splits = [("overall", "all clips")]
    if all("training" in m["eval"] and "held_out" in m["eval"] for m in manifests.values()) and \
            "training" in first["teacher_eval"]:
        splits += [("training", "training clips"), ("held_out", "held-out clips")]
    for i, (key, title) in enumerate(splits):
        if len(splits) > 1:
            print(("\n" if i else "") + f"{title}:\n")
        print("| method | Succ | E_g-mpjpe mm | E_g-rot deg | E_l-rot deg | J_norm | paper (Succ / mm / deg / deg / J_norm) |")
        print("|---|---|---|---|---|---|---|")
        print(row("scratch (teacher)", first["teacher_eval"][key], PAPER["scratch"]))
        for level, manifest in sorted(manifests.items()):
            print(row(f"z{level}", manifest["eval"][key], PAPER[f"z{level}"]))
    if "--clips" in sys.argv:
        print()
        names = [c["name"] for c in first["teacher_eval"]["clips"]]
        header = " | ".join(["teacher"] + [f"z{level}" for level in sorted(manifests)])
        print(f"| clip | {header} (Succ, E_g-mpjpe mm) |")
        print("|---|" + "---|" * (1 + len(manifests)))
        sources = [first["teacher_eval"]] + [manifests[level]["eval"] for level in sorted(manifests)]
        for i, name in enumerate(names):
            cells = [f"{'yes' if s['clips'][i]['success'] else 'no'}, {s['clips'][i]['g_mpjpe_mm']:.1f}" for s in sources]
            print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()

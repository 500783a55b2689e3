#!/usr/bin/python3
"""Prints the evaluation table of an exported teacher (mpyr export teacher) as Markdown: per clip
and overall, Succ and E_g-mpjpe under PHC's failure rule and under the strict training rule, from
the manifest's "eval" and "eval_strict" members, as docs/teacher.md shows it.

usage: scripts/teacher_table.py [MODEL_DIR]   (default assets/models/teacher)
"""
import json
import pathlib
import sys


def main():
    model = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "assets/models/teacher")
    path = model / "manifest.json"
    try:
        manifest = json.loads(path.read_text())
        phc, strict = manifest["eval"], manifest["eval_strict"]
    except (OSError, json.JSONDecodeError, KeyError) as error:
        sys.exit(f"{path}: not an exported teacher manifest ({error})")
    strict_clips = {clip["name"]: clip for clip in strict["clips"]}
    print("| clip | Succ (PHC rule) | E_g-mpjpe mm | Succ (strict) | E_g-mpjpe mm (strict) |")
    print("|---|---|---|---|---|")
    for clip in phc["clips"]:
        other = strict_clips[clip["name"]]
        print(f"| {clip['name']} | {'yes' if clip['success'] else 'no'} | {clip['g_mpjpe_mm']:.1f} | "
              f"{'yes' if other['success'] else 'no'} | {other['g_mpjpe_mm']:.1f} |")
    a, b = phc["overall"], strict["overall"]
    print(f"| **overall** | **{100 * a['success_rate']:.0f} %** | **{a['g_mpjpe_mm']:.1f}** | "
          f"**{100 * b['success_rate']:.0f} %** | **{b['g_mpjpe_mm']:.1f}** |")
    print()
    print(f"Overall E_g-rot {a['g_rot_deg']:.1f} deg, E_l-rot {a['l_rot_deg']:.1f} deg, "
          f"J_norm {a['j_norm']:.1f} rad/s^2 (PHC rule).")


if __name__ == "__main__":
    main()

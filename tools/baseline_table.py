#!/usr/bin/python3
"""The baseline table of the README: the classical controller over 100 starts of each scenario.

    /usr/bin/python3 tools/baseline_table.py [DOCKSIM] [--out DIR]

Runs `docksim run SCENARIO --episodes 100 --seed 0 --out DIR/<scenario> --force` (DOCKSIM defaults to
build/tools/docksim, DIR to runs/baseline-table) for every scenario below, and prints the
Markdown table from each summary.json: docked (the scenario's success test: the nose in the
bore), mean steps to goal, contact onsets per episode by zone, the largest contact impulse.
Standard library only.
"""
import json
import os
import subprocess
import sys

SCENARIOS = [
    ("paper-2d", "still water"),
    ("pyramid-3d", "6 DOF"),
    ("cross-current-2d", "0.3 m/s across the axis"),
    ("cross-current-gm-2d", "Gauss-Markov, mean 0.3 m/s"),
    ("cross-current-3d", "6 DOF, 0.3 m/s across"),
]


def main():
    args = [a for a in sys.argv[1:] if a != "--out"]
    out = "runs/baseline-table"
    if "--out" in sys.argv:
        out = sys.argv[sys.argv.index("--out") + 1]
        args.remove(out)
    docksim = args[0] if args else "build/tools/docksim"
    print("| scenario | docked (nose in the bore) | steps to goal | contacts per episode (outside / mouth / cone / bore) "
          "| largest contact impulse [N s] |")
    print("|---|---|---|---|---|")
    for name, what in SCENARIOS:
        d = os.path.join(out, name)
        subprocess.run([docksim, "run", f"scenarios/{name}.yaml", "--episodes", "100", "--seed", "0", "--out", d,
                        "--force"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        z = [s[f"mean_contacts_{k}"] for k in ("outside", "mouth", "cone", "bore")]
        print(f"| `{name}` ({what}) | {s['docked']}/{s['episodes']} | {s['mean_steps_to_goal']:.1f} | "
              f"{s['mean_contacts']:.1f} ({z[0]:.2f} / {z[1]:.2f} / {z[2]:.1f} / {z[3]:.2f}) | {s['max_impulse_Ns']:.1f} |")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Applies docksim's shipping rule to a selection directory: every seed_*/eval_full.json under it
(each one `docksim eval RUN/policy_best.npz --protocol full --episodes 100 --seed 1000 --out
DIR/seed_S`), the highest docked count wins, ties broken by the fewest contacts with the outside
of the station per episode, then by the lower seed. Prints the table (Markdown) and the chosen
seed; writes nothing.

  /usr/bin/python3 tools/select_policy.py results/agents/shipping/paper-2d-sac-selection
Exit status 2 if the directory holds no seed_*/eval_full.json or a file lacks the fields.
"""
import glob
import json
import os
import re
import sys


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = []
    for path in sorted(glob.glob(os.path.join(argv[1], "seed_*", "eval_full.json"))):
        m = re.search(r"seed_(\d+)", path)
        try:
            with open(path) as f:
                run = json.load(f)["runs"][0]
            rows.append((int(m.group(1)), int(run["docked"]), int(run["episodes"]),
                         float(run["mean_contacts_outside"]), run["mean_steps_to_goal"], run["policy"]))
        except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
            print(f"{path}: cannot read the selection result ({e!r})", file=sys.stderr)
            return 2
    if not rows:
        print(f"{argv[1]}: no seed_*/eval_full.json", file=sys.stderr)
        return 2
    rows.sort()
    print("| seed | docked | outside contacts per episode | steps to goal | policy |")
    print("|---|---|---|---|---|")
    for seed, docked, n, outside, steps, policy in rows:
        steps_text = "" if steps is None else f"{float(steps):.1f}"  # None: nothing docked
        print(f"| {seed} | {docked}/{n} | {outside:.2f} | {steps_text} | {policy} |")
    best = min(rows, key=lambda r: (-r[1], r[3], r[0]))
    print(f"\nchosen: seed {best[0]} ({best[1]}/{best[2]} docked, {best[3]:.2f} outside contacts per episode)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

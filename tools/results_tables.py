#!/usr/bin/env python3
"""Markdown tables of docs/results.md from the files `docksim train` and `docksim eval` leave.

    tools/results_tables.py [RESULTS_DIR]        (default results/)

Reads, for each row below, GROUP/seed_*/train_log.csv (training episodes, wall clock),
GROUP/eval.json (`docksim eval GROUP`: the paper protocol, 2 runs x 5 episodes) and
GROUP/eval_full.json (`docksim eval GROUP --protocol full --episodes 100`, the same 100 starts
for every policy, with the interquartile mean and its bootstrap interval over seeds); with
--policy best the same as eval_best.json / eval_full_best.json. Success is the scenario's test:
the nose in the station's bore. The second table splits the 100 episodes by where they start
(nose x < 0: in front of the station's opening, else behind it), from each record's
start_nose_m; the third, where each episode ends, from its final_nose_m. Standard library only; a missing group is reported and skipped.
"""
import csv
import json
import math
import os
import sys

EXPERIMENT = [  # label, group directory under RESULTS_DIR, policy (last or best)
    ("PPO", "paper-experiment/paper-2d/ppo", "last"),
    ("SAC", "paper-experiment/paper-2d/sac", "last"),
    ("TD3", "paper-experiment/paper-2d/td3", "last"),
    ("SAC, R_anderlini", "paper-experiment/paper-2d-anderlini/sac", "last"),
    ("PPO, best periodic evaluation", "paper-experiment/paper-2d/ppo", "best"),
    ("SAC, best periodic evaluation", "paper-experiment/paper-2d/sac", "best"),
    ("TD3, best periodic evaluation", "paper-experiment/paper-2d/td3", "best"),
    ("TD3, 2e5 steps (continued)", "paper-experiment/paper-2d/td3_2e5", "last"),
    ("TD3, 2e5 steps, best periodic evaluation", "paper-experiment/paper-2d/td3_2e5", "best"),
    ("baseline (LOS + PID)", "paper-experiment/paper-2d/baseline", "last"),
]


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None


def num(v, d=1):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{d}f}"


def seeds(group):
    if not os.path.isdir(group):
        return []
    return sorted(d for d in os.listdir(group) if d.startswith("seed_") and os.path.isdir(os.path.join(group, d)))


def training(group, seed):
    """(episodes, wall clock [s]) of one run from its train_log.csv."""
    path = os.path.join(group, seed, "train_log.csv")
    if not os.path.exists(path):
        return None, None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return (int(rows[-1]["episode"]), float(rows[-1]["wall_time_s"])) if rows else (0, 0.0)


def per_seed_cells(ev):
    return ", ".join(f"{r['docked']}/{r['episodes']}" for r in ev["runs"])


def agg_cell(ev, key, scale=1.0, unit=""):
    a = ev.get("aggregate")
    if not a or a[key]["iqm"] is None:
        return "–"
    c = a[key]
    return f"{num(scale * c['iqm'])}{unit} [{num(scale * c['ci_low'])}, {num(scale * c['ci_high'])}]"


def group_evals(root, rel, which):
    group = os.path.join(root, rel)
    suffix = "_best" if which == "best" else ""
    paper, full = load(os.path.join(group, f"eval{suffix}.json")), load(os.path.join(group, f"eval_full{suffix}.json"))
    if paper is None and full is None and len(seeds(group)) == 1:  # one run: eval writes into it
        one = os.path.join(group, seeds(group)[0])
        paper, full = load(os.path.join(one, f"eval{suffix}.json")), load(os.path.join(one, f"eval_full{suffix}.json"))
    return group, paper, full


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "results"
    print("| agent | seeds | training episodes | wall clock per run [s] | paper protocol: docked per seed (of 10) "
          "| steps to goal per seed | 100 episodes: docked per seed | IQM success [95% CI] "
          "| IQM steps to goal [95% CI] | IQM return [95% CI] | contacts per episode, outside / inside (mean over seeds) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, rel, which in EXPERIMENT:
        group, paper, full = group_evals(root, rel, which)
        if paper is None or full is None:
            print(f"<!-- {label}: {group}/eval*.json missing -->")
            continue
        ss = seeds(group)
        tr = [training(group, s) for s in ss]
        eps = ", ".join(str(e) for e, _ in tr if e is not None) or "–"
        wall = ", ".join(f"{w:.0f}" for _, w in tr if w is not None) or "–"
        steps = ", ".join(num(r["mean_steps_to_goal"]) for r in paper["runs"])
        if "aggregate" in full:
            iqm = (agg_cell(full, "success_rate", 100, "%"), agg_cell(full, "mean_steps_to_goal"),
                   agg_cell(full, "mean_return"))
        else:  # one run: its own figures
            r = full["runs"][0]
            iqm = (f"{num(100 * r['success_rate'])}%", num(r["mean_steps_to_goal"]), num(r["mean_return"]))
        runs = full["runs"]
        outside = sum(r["mean_contacts_outside"] for r in runs) / len(runs)
        inside = sum(r["mean_contacts_mouth"] + r["mean_contacts_cone"] + r["mean_contacts_bore"] for r in runs) / len(runs)
        print(f"| {label} | {len(ss) or len(runs)} | {eps} | {wall} | {per_seed_cells(paper)} | {steps} "
              f"| {per_seed_cells(full)} | {iqm[0]} | {iqm[1]} | {iqm[2]} | {outside:.2f} / {inside:.2f} |")
    side_table(root)
    ends_table(root)


def side_table(root):
    print("\n### Docked by start side (the 100 episodes: nose in front of the opening, x < 0, or behind the station)\n")
    print("| agent | seed | docked from in front | docked from behind | steps to goal, in front | steps to goal, behind |")
    print("|---|---|---|---|---|---|")
    for label, rel, which in EXPERIMENT:
        _, _, full = group_evals(root, rel, which)
        if full is None:
            continue
        for r in full["runs"]:
            cells = []
            for behind in (False, True):
                eps = [e for e in r["records"] if (e["start_nose_m"][0] > 0) == behind]
                docked = [e for e in eps if e["success"]]
                cells.append((f"{len(docked)}/{len(eps)}",
                              num(sum(e["steps"] for e in docked) / len(docked)) if docked else "–"))
            print(f"| {label} | {r['label']} | {cells[0][0]} | {cells[1][0]} | {cells[0][1]} | {cells[1][1]} |")


# Where an episode ends, from its last state (final_nose_m, reason, inside_capture), not from the
# success flag. The paper-2d station: tube from x = -1.8 m (entrance) to 0 (back plate), outer
# radius 0.19 m; "beside the station" is a nose alongside the tube or cone, outside the bore and
# less than 1 m off the axis.
ENDS = ["docked", "in the bore's entrance, not docked", "beside the station (< 1 m off the axis)", "behind the station",
        "left the workspace", "elsewhere (time limit)"]


def end_kind(e):
    x, y = e["final_nose_m"][0], e["final_nose_m"][1]
    if e["success"]:
        return ENDS[0]
    if e["reason"] == "left_workspace":
        return ENDS[4]
    if e.get("inside_capture"):
        return ENDS[1]
    if -1.8 <= x <= 0.05 and abs(y) < 1.0:
        return ENDS[2]
    if x > 0.05:
        return ENDS[3]
    return ENDS[5]


def ends_table(root):
    print("\n### How the 100 episodes end (from each episode's last state)\n")
    print("| agent | seed | " + " | ".join(ENDS) + " |")
    print("|---|---|" + "---|" * len(ENDS))
    for label, rel, which in EXPERIMENT:
        _, _, full = group_evals(root, rel, which)
        if full is None:
            continue
        for r in full["runs"]:
            kinds = [end_kind(e) for e in r["records"]]
            print(f"| {label} | {r['label']} | " + " | ".join(str(kinds.count(k)) for k in ENDS) + " |")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Markdown tables of docs/results.md from the files `docksim train` and `docksim eval` leave.

    tools/results_tables.py [RUNS_DIR]        (default runs/)

Reads, for each row below, GROUP/seed_*/train_log.csv (training episodes, wall clock),
GROUP/eval.json (`docksim eval GROUP`, the paper protocol: 2 runs x 5 episodes) and
GROUP/eval_full.json (`docksim eval GROUP --protocol full --episodes 100`, with the
interquartile mean and its bootstrap interval over seeds). The baseline row reads
runs/paper-2d/baseline/eval{,_full}.json (`docksim eval baseline --scenario ... --out ...`).
The second table splits the 100 episodes of the full protocol by where they start, in front of
the station's opening (nose x < 0) or behind it, from the first rows of the trajectories of
runs/paper-2d/baseline_100 (`docksim run scenarios/paper-2d.yaml --controller baseline
--episodes 100 --out runs/paper-2d/baseline_100`: the same 100 starts, since an episode's start
depends only on the seed sequence). Standard library only; a missing group is reported and skipped.
"""
import csv
import json
import math
import os
import sys

ROWS = [  # label, group directory under RUNS_DIR
    ("PPO", "paper-2d/ppo"),
    ("SAC", "paper-2d/sac"),
    ("TD3", "paper-2d/td3"),
    ("SAC, R_anderlini", "paper-2d-anderlini/sac"),
    ("TD3, 2e5 steps (continued)", "paper-2d/td3_2e5"),
    ("TD3, reward × 1e-3", "paper-2d/td3_reward_scale_1e-3"),
    ("baseline (LOS + PID)", "paper-2d/baseline"),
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


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "runs"
    print("### Per group (docksim)\n")
    print("| agent | seeds | training episodes | wall clock per run [s] | paper protocol: docked per seed (of 10) "
          "| steps to goal per seed | return per seed (mean ± std) | 100 episodes: docked per seed "
          "| IQM success [95% CI] | IQM steps to goal [95% CI] | IQM return [95% CI] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, rel in ROWS:
        group = os.path.join(root, rel)
        paper, full = load(os.path.join(group, "eval.json")), load(os.path.join(group, "eval_full.json"))
        if paper is None and full is None and len(seeds(group)) == 1:  # one run: eval writes into it
            one = os.path.join(group, seeds(group)[0])
            paper, full = load(os.path.join(one, "eval.json")), load(os.path.join(one, "eval_full.json"))
        if paper is None or full is None:
            print(f"<!-- {label}: {group}/eval.json or eval_full.json missing -->")
            continue
        ss = seeds(group)
        tr = [training(group, s) for s in ss]
        eps = ", ".join(str(e) for e, _ in tr if e is not None) or "–"
        wall = ", ".join(f"{w:.0f}" for _, w in tr if w is not None) or "–"
        steps = ", ".join(num(r["mean_steps_to_goal"]) for r in paper["runs"])
        rets = ", ".join(f"{num(r['mean_return'], 0)} ± {num(r['std_return'], 0)}" for r in paper["runs"])
        if "aggregate" in full:
            iqm = (agg_cell(full, "success_rate", 100, "%"), agg_cell(full, "mean_steps_to_goal"),
                   agg_cell(full, "mean_return"))
        else:  # one run: its own figures
            r = full["runs"][0]
            iqm = (f"{num(100 * r['success_rate'])}%", num(r["mean_steps_to_goal"]), num(r["mean_return"]))
        print(f"| {label} | {len(ss) or len(full['runs'])} | {eps} | {wall} | {per_seed_cells(paper)} | {steps} | {rets} "
              f"| {per_seed_cells(full)} | {iqm[0]} | {iqm[1]} | {iqm[2]} |")
    side_table(root)


def start_sides(root):
    """Per episode of the full protocol: True if it starts behind the station (nose x > 0)."""
    d = os.path.join(root, "paper-2d/baseline_100/episodes")
    if not os.path.isdir(d):
        return None
    sides = []
    for name in sorted(os.listdir(d)):
        with open(os.path.join(d, name)) as f:
            sides.append(float(next(csv.DictReader(f))["nose_x"]) > 0)
    return sides


def side_table(root):
    sides = start_sides(root)
    if sides is None:
        print("<!-- runs/paper-2d/baseline_100 missing: no split by start side -->")
        return
    print(f"\n### Docked by start side ({len(sides)} episodes: {len(sides) - sum(sides)} in front of the opening, "
          f"{sum(sides)} behind the station)\n")
    print("| agent | seed | docked from in front | docked from behind | steps to goal, in front | steps to goal, behind |")
    print("|---|---|---|---|---|---|")
    for label, rel in ROWS:
        full = load(os.path.join(root, rel, "eval_full.json"))
        if full is None:
            continue
        for r in full["runs"]:
            recs = r["records"]
            if len(recs) != len(sides):
                continue
            cells = []
            for behind in (False, True):
                eps = [e for e, b in zip(recs, sides) if b == behind]
                docked = [e for e in eps if e["success"]]
                cells.append((f"{len(docked)}/{len(eps)}",
                              num(sum(e["steps"] for e in docked) / len(docked)) if docked else "–"))
            print(f"| {label} | {r['label']} | {cells[0][0]} | {cells[1][0]} | {cells[0][1]} | {cells[1][1]} |")


if __name__ == "__main__":
    main()

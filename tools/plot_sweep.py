#!/usr/bin/python3
"""rliable's figures of a docksim sweep, drawn from the numbers docksim computed
(OUT/aggregate/aggregate.json, written by `docksim sweep FILE --aggregate`):

    plot_sweep.py AGGREGATE.json --out DIR

writes into DIR
  interval_estimates.png          median, IQM, mean and optimality gap of each method with their
                                  95% stratified-bootstrap CIs (rliable's plot_interval_estimates)
  performance_profile.png         the score distribution: fraction of runs x tasks with success
                                  rate > tau, with its CI band (plot_performance_profiles)
  probability_of_improvement.png  P(X > Y) of each pair with its CI (plot_probability_of_improvement)
  sample_efficiency.png           IQM success of the periodic evaluations against training steps
Only draws: every number comes from the JSON. Bad input: one message on stderr, exit status 2.
Runs headless (Agg backend); needs /usr/bin/python3 with numpy and matplotlib.
"""
import argparse
import json
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")


class InputError(Exception):
    pass


def load(path):
    try:
        with open(path) as f:
            j = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot open file ({e.strerror})")
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}:{e.colno}: not JSON ({e.msg})")
    for key in ("methods", "aggregate", "performance_profile", "probability_of_improvement", "sample_efficiency"):
        if key not in j:
            raise InputError(f"{path}: {key}: missing (expected the aggregate.json of docksim sweep)")
    return j


def nums(v):
    return float("nan") if v is None else float(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("aggregate", help="OUT/aggregate/aggregate.json")
    ap.add_argument("--out", required=True, help="directory for the PNG files")
    a = ap.parse_args()
    try:
        j = load(a.aggregate)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    import matplotlib.pyplot as plt
    import numpy as np

    os.makedirs(a.out, exist_ok=True)
    methods = [m for m in j["methods"] if m in j["aggregate"]]
    colors = {m: plt.cm.tab10(i % 10) for i, m in enumerate(j["methods"])}
    title = f"sweep {j.get('sweep', '')}: success rate over {len(j.get('tasks', []))} task(s)"

    # ---- aggregate metrics with CIs --------------------------------------------------------
    names = [("median", "Median"), ("iqm", "IQM"), ("mean", "Mean"), ("optimality_gap", "Optimality gap")]
    fig, axes = plt.subplots(1, 4, figsize=(14, 0.6 * len(methods) + 1.6), sharey=True)
    for ax, (key, label) in zip(axes, names):
        for y, m in enumerate(methods):
            e = j["aggregate"][m][key]
            lo, hi, pt = nums(e["low"]), nums(e["high"]), nums(e["point"])
            ax.barh(y, hi - lo, left=lo, height=0.6, color=colors[m], alpha=0.75)
            ax.vlines(pt, y - 0.3, y + 0.3, color="k", lw=1.5)
        ax.set_title(label)
        ax.set_xlim(-0.02, 1.02)
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(range(len(methods)))
    axes[0].set_yticklabels(methods)
    axes[0].invert_yaxis()  # the first method at the top
    fig.suptitle(title + " (95% CIs)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "interval_estimates.png"), dpi=110)
    plt.close(fig)

    # ---- performance profile ---------------------------------------------------------------
    prof = j["performance_profile"]
    taus = np.array(prof["taus"], dtype=float)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for m in methods:
        p = prof[m]
        ax.plot(taus, p["point"], color=colors[m], label=m, lw=2)
        ax.fill_between(taus, p["low"], p["high"], color=colors[m], alpha=0.2)
    ax.set_xlabel(r"success rate $(\tau)$")
    ax.set_ylabel(r"fraction of runs with score $> \tau$")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("performance profile (score distribution)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "performance_profile.png"), dpi=110)
    plt.close(fig)

    # ---- probability of improvement (each pair once, in the sweep's order) -------------------
    order = {m: i for i, m in enumerate(j["methods"])}
    pairs = [p for p in j["probability_of_improvement"] if order[p["x"]] < order[p["y"]]]
    fig, ax = plt.subplots(figsize=(6.5, 0.5 * max(1, len(pairs)) + 1.4))
    for y, p in enumerate(pairs):
        lo, hi, pt = nums(p["low"]), nums(p["high"]), nums(p["point"])
        ax.barh(y, hi - lo, left=lo, height=0.6, color=colors[p["x"]], alpha=0.75)
        ax.vlines(pt, y - 0.3, y + 0.3, color="k", lw=1.5)
    ax.set_yticks(range(len(pairs)))
    ax.set_yticklabels([f"P({p['x']} > {p['y']})" for p in pairs])
    ax.axvline(0.5, color="gray", ls="--", lw=1)
    ax.set_xlim(-0.02, 1.02)
    ax.set_xlabel("probability of improvement")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "probability_of_improvement.png"), dpi=110)
    plt.close(fig)

    # ---- sample efficiency (none in a comparison of sweeps: its curves stay in the sweeps) -----
    if not any(c.get("steps") for c in j["sample_efficiency"].values()):
        return 0
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for m in methods:
        c = j["sample_efficiency"].get(m)
        if not c or not c["steps"]:
            continue
        ax.plot(c["steps"], c["point"], color=colors[m], label=m, lw=2, marker="o", ms=3)
        ax.fill_between(c["steps"], c["low"], c["high"], color=colors[m], alpha=0.2)
    ax.set_xlabel("environment steps")
    ax.set_ylabel("IQM success rate (deterministic evaluations)")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sample_efficiency.png"), dpi=110)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())

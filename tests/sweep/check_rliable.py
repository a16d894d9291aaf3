#!/usr/bin/python3
"""Checks a sweep's aggregate (OUT/aggregate of `docksim sweep`) against rliable's definitions,
recomputed here with numpy and scipy from the exported score matrices:

    check_rliable.py OUT/aggregate

- scores.npz opens with np.load and is rliable's score_dict (one runs x tasks array per method),
  equal to scores/<method>.csv read with np.loadtxt;
- every point estimate in aggregate.json equals rliable's metrics: aggregate_iqm
  (scipy.stats.trim_mean(x, 0.25, axis=None)), aggregate_median / aggregate_mean (of the task
  means), aggregate_optimality_gap (gamma = 1), score distributions (mean(x > tau)) and
  probability_of_improvement (per task the Mann-Whitney U, 'greater', over n_x n_y; 0.5 where
  both columns are equal; averaged over tasks);
- every interval brackets its point estimate, and is the percentile interval of a stratified
  bootstrap: a bootstrap of our own (numpy, 20000 resamples, each task's runs drawn with
  replacement; the two matrices of a probability of improvement drawn independently, as
  rliable's StratifiedBootstrap and StratifiedIndependentBootstrap) puts docksim's lower end
  between its 0.2nd and 8th percentiles and the upper end between its 92nd and 99.8th (docksim
  draws fewer resamples with another generator, so the ends agree in distribution, not to the
  digit: with 200 or more resamples a correct 95 % interval's ends miss these ranges with a
  probability below 1e-3 each, while an 80 % interval's ends fall outside them).
Prints what it checked; exit status 1 on a mismatch.
"""
import json
import os
import sys

import numpy as np
import scipy.stats


def poi(x, y):
    out = []
    for t in range(x.shape[1]):
        if np.array_equal(x[:, t], y[:, t]):
            out.append(0.5)
        else:
            u = scipy.stats.mannwhitneyu(x[:, t], y[:, t], alternative="greater").statistic
            out.append(u / (x.shape[0] * y.shape[0]))
    return float(np.mean(out))


REPS = 20000


def stratified(x, rng):
    """REPS stratified resamples of x (runs x tasks): array (REPS, runs, tasks)."""
    n, m = x.shape
    idx = rng.integers(0, n, size=(REPS, n, m))
    return np.take_along_axis(np.broadcast_to(x, (REPS, n, m)), idx, axis=1)


def metrics(b):
    """median, IQM, mean, optimality gap of every resample b (REPS, runs, tasks)."""
    flat = np.sort(b.reshape(b.shape[0], -1), axis=1)
    k = int(0.25 * flat.shape[1])  # scipy.stats.trim_mean's cut
    means = b.mean(axis=1)
    return {"median": np.median(means, axis=1), "iqm": flat[:, k:flat.shape[1] - k].mean(axis=1),
            "mean": means.mean(axis=1), "optimality_gap": 1 - np.minimum(b, 1).reshape(b.shape[0], -1).mean(axis=1)}


def poi_batch(bx, by):
    """P(X > Y) of every pair of resamples (REPS, runs, tasks)."""
    gt = (bx[:, :, None, :] > by[:, None, :, :]).mean(axis=(1, 2))
    eq = (bx[:, :, None, :] == by[:, None, :, :]).mean(axis=(1, 2))
    return (gt + 0.5 * eq).mean(axis=1)


def levels(dist, v):
    """The range of percentile levels of v in the sorted bootstrap distribution (ties: a range)."""
    return np.searchsorted(dist, v - 1e-12, "left") / len(dist), np.searchsorted(dist, v + 1e-12, "right") / len(dist)


def main():
    d = sys.argv[1]
    j = json.load(open(os.path.join(d, "aggregate.json")))
    scores = dict(np.load(os.path.join(d, "scores.npz")).items())
    bad = []

    def same(what, got, want):
        if not np.isclose(got, want, rtol=0, atol=1e-12):
            bad.append(f"{what}: docksim {got!r}, rliable {want!r}")

    def bracket(what, e):
        if not (e["low"] - 1e-12 <= e["point"] <= e["high"] + 1e-12):
            bad.append(f"{what}: interval [{e['low']}, {e['high']}] misses {e['point']}")

    rng = np.random.default_rng(12345)
    n_ci = 0

    def in_distribution(what, e, dist):
        nonlocal n_ci
        dist = np.sort(dist)
        lo_a, lo_b = levels(dist, e["low"])
        hi_a, hi_b = levels(dist, e["high"])
        if lo_b < 0.002 or lo_a > 0.08 or hi_b < 0.92 or hi_a > 0.998:
            bad.append(f"{what}: interval [{e['low']}, {e['high']}] at bootstrap levels "
                       f"[{lo_a:.4f}..{lo_b:.4f}, {hi_a:.4f}..{hi_b:.4f}], expected about 0.025 and 0.975")
        n_ci += 1

    tasks = j["tasks"]
    for m, x in scores.items():
        csv = np.loadtxt(os.path.join(d, "scores", m + ".csv"), delimiter=",", skiprows=1, ndmin=2)
        if csv.shape != x.shape or not np.array_equal(csv, x):
            bad.append(f"scores/{m}.csv differs from scores.npz[{m}]")
        if x.shape != (len(j["matrix_seeds"][m]), len(tasks)):
            bad.append(f"{m}: matrix shape {x.shape}, expected runs x tasks")
        a = j["aggregate"][m]
        same(f"{m} IQM", a["iqm"]["point"], scipy.stats.trim_mean(x, proportiontocut=0.25, axis=None))
        same(f"{m} median", a["median"]["point"], np.median(np.mean(x, axis=0)))
        same(f"{m} mean", a["mean"]["point"], np.mean(np.mean(x, axis=0)))
        same(f"{m} optimality gap", a["optimality_gap"]["point"], 1 - np.mean(np.minimum(x, 1)))
        boot = metrics(stratified(x, rng))
        for k in ("iqm", "median", "mean", "optimality_gap"):
            bracket(f"{m} {k}", a[k])
            in_distribution(f"{m} {k}", a[k], boot[k])
        prof = j["performance_profile"]
        for i, tau in enumerate(prof["taus"]):
            same(f"{m} profile at {tau}", prof[m]["point"][i], np.mean(x > tau))
    for p in j["probability_of_improvement"]:
        same(f"P({p['x']} > {p['y']})", p["point"], poi(scores[p["x"]], scores[p["y"]]))
        bracket(f"P({p['x']} > {p['y']})", p)
        x, y = scores[p["x"]], scores[p["y"]]
        in_distribution(f"P({p['x']} > {p['y']})", p, poi_batch(stratified(x, rng), stratified(y, rng)))
    n_poi = len(j["probability_of_improvement"])
    if bad:
        print("\n".join(bad))
        return 1
    print(f"rliable check: {len(scores)} methods x {len(tasks)} tasks, {n_poi} probabilities of improvement, "
          f"{len(j['performance_profile']['taus'])} profile points: all equal to rliable's definitions; "
          f"{n_ci} intervals agree with a stratified bootstrap of {REPS} resamples")
    return 0


if __name__ == "__main__":
    sys.exit(main())

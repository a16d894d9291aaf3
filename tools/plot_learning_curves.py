#!/usr/bin/python3
"""Learning curves of docksim training runs: episode return and success rate against
environment steps, one PNG with two panels. With several logs (seeds), the line is the mean over
seeds and the band its 95 % confidence interval: a percentile bootstrap of the mean over seeds
(seeds drawn with replacement, 10 000 resamples, numpy's default_rng(0): the same logs give the
same band; with one task this is rliable's stratified bootstrap; with 3 seeds it is about the
seeds' range, one seed drawn 3 times having probability 1/27 > 2.5 %);
with one log, the smoothed curve over its raw episodes.

    plot_learning_curves.py --out FILE.png [--label NAME] LOG.csv [[--label NAME] LOG.csv ...]
                            [--window N] [--title TEXT]

Each LOG.csv (written by `docksim train`, e.g. RUN/train_log.csv or RUN/seed_*/train_log.csv) has
a header with at least the columns step, return, success (0/1), one row per finished episode;
other columns (episode, length, ...) are ignored; lines starting with '#' are comments. Curves are
rolling means over the last N episodes (default: 1/20 of the shortest log, 1..200), put on a
common step grid by linear interpolation. Prints a Markdown table of the final values (the mean
over the last window of each log) to stdout. Bad input: one message on stderr, exit status 2.

Runs headless (Agg backend); needs /usr/bin/python3 with numpy and matplotlib.
"""
import argparse
import csv
import math
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")

REQUIRED = ("step", "return", "success")


class InputError(Exception):
    pass


def read_log(path):
    """Returns (steps, returns, successes) as lists of floats, in file order."""
    try:
        with open(path, newline="") as f:
            lines = [(n, line) for n, line in enumerate(f, 1) if line.strip() and not line.startswith("#")]
    except OSError as e:
        raise InputError(f"{path}: cannot open file ({e.strerror})")
    if not lines:
        raise InputError(f"{path}: file is empty (expected a header with {', '.join(REQUIRED)})")
    header = [h.strip() for h in next(csv.reader([lines[0][1]]))]
    for name in REQUIRED:
        if name not in header:
            raise InputError(f"{path}:{lines[0][0]}: missing column '{name}' (expected {', '.join(REQUIRED)})")
    idx = [header.index(name) for name in REQUIRED]
    cols = ([], [], [])
    for n, line in lines[1:]:
        cells = next(csv.reader([line]))
        if len(cells) != len(header):
            raise InputError(f"{path}:{n}: wrong number of columns (got {len(cells)}, expected {len(header)})")
        for out, i, name in zip(cols, idx, REQUIRED):
            try:
                v = float(cells[i])
            except ValueError:
                v = math.nan
            if not math.isfinite(v):
                raise InputError(f"{path}:{n}:{i + 1}: {name}: expected a finite number (got '{cells[i].strip()}')")
            out.append(v)
    if not cols[0]:
        raise InputError(f"{path}: no rows (expected one row per episode)")
    if any(b < a for a, b in zip(cols[0], cols[0][1:])):
        raise InputError(f"{path}: step decreases (expected non-decreasing environment steps)")
    return cols


def rolling_mean(np, x, window):
    c = np.cumsum(np.insert(np.asarray(x, dtype=float), 0, 0.0))
    n = np.arange(1, len(x) + 1)
    lo = np.maximum(n - window, 0)
    return (c[n] - c[lo]) / (n - lo)


BOOTSTRAP_RESAMPLES = 10000


def bootstrap_ci(np, y, level=0.95, reps=BOOTSTRAP_RESAMPLES, seed=0):
    """Percentile bootstrap interval of the mean over the rows of y (seeds x grid points)."""
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, y.shape[0], size=(reps, y.shape[0]))
    means = y[idx].mean(axis=1)
    tail = 100 * (1 - level) / 2
    return np.percentile(means, tail, axis=0), np.percentile(means, 100 - tail, axis=0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="output PNG")
    ap.add_argument("--window", type=int, default=0, help="smoothing window [episodes] (0: automatic)")
    ap.add_argument("--title", default="", help="figure title")
    ap.add_argument("--label", action="append", default=[], help="name of the next log (repeatable)")
    ap.add_argument("logs", nargs="+", help="train_log.csv files (one per seed)")
    # --label NAME LOG pairs: argparse collects labels in order; pair them with the logs.
    args = ap.parse_intermixed_args()
    if args.window < 0:
        raise InputError(f"--window must be >= 0 (got {args.window})")
    labels = args.label + [os.path.basename(os.path.dirname(os.path.abspath(p))) or p for p in args.logs[len(args.label):]]

    import numpy as np
    import matplotlib.pyplot as plt
    from matplotlib.ticker import EngFormatter

    data = [read_log(p) for p in args.logs]
    shortest = min(len(d[0]) for d in data)
    window = args.window or min(max(shortest // 20, 1), 200)
    smooth = [(np.asarray(s), rolling_mean(np, r, window), 100 * rolling_mean(np, k, window)) for s, r, k in data]
    # Common grid over the steps every log covers.
    lo = max(s[0] for s, _, _ in smooth)
    hi = min(s[-1] for s, _, _ in smooth)
    grid = np.linspace(lo, hi, 300) if hi > lo else np.array([lo])
    ret = np.array([np.interp(grid, s, r) for s, r, _ in smooth])
    suc = np.array([np.interp(grid, s, k) for s, _, k in smooth])

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.0), dpi=140)
    colour = "#1f77b4"
    for ax, y, name, raw_index in ((axes[0], ret, "episode return", 1), (axes[1], suc, "success rate [%]", 2)):
        if len(data) == 1:
            s, r, k = data[0]
            raw = np.asarray(r if raw_index == 1 else 100 * np.asarray(k))
            if raw_index == 1:
                ax.plot(s, raw, ".", ms=2, color=colour, alpha=0.25, label="episodes")
            ax.plot(grid, y[0], color=colour, lw=2, label=f"{labels[0]} (window {window})")
        else:
            mean = y.mean(axis=0)
            lo_band, hi_band = bootstrap_ci(np, y)
            ax.fill_between(grid, lo_band, hi_band, color=colour, alpha=0.25, lw=0,
                            label="95 % CI of the mean (bootstrap over seeds)")
            ax.plot(grid, mean, color=colour, lw=2, label=f"mean of {len(data)} seeds (window {window})")
        ax.set_xlabel("environment steps")
        ax.set_ylabel(name)
        ax.xaxis.set_major_formatter(EngFormatter(sep=""))
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[1].set_ylim(-3, 103)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    out_dir = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(out_dir, exist_ok=True)
    tmp = f"{args.out}.tmp{os.getpid()}.png"
    fig.savefig(tmp)
    os.replace(tmp, args.out)

    print("| log | episodes | steps | final return | final success rate |")
    print("|---|---:|---:|---:|---:|")
    finals = []
    for label, (s, r, k) in zip(labels, data):
        fr, fk = float(np.mean(r[-window:])), 100 * float(np.mean(k[-window:]))
        finals.append((fr, fk))
        print(f"| {label} | {len(s)} | {int(s[-1])} | {fr:.1f} | {fk:.1f}% |")
    if len(data) > 1:
        fr = np.array([f[0] for f in finals])
        fk = np.array([f[1] for f in finals])
        print(f"| mean ± std | | | {fr.mean():.1f} ± {fr.std():.1f} | {fk.mean():.1f} ± {fk.std():.1f}% |")
        (rl,), (rh,) = bootstrap_ci(np, fr[:, None])
        (kl,), (kh,) = bootstrap_ci(np, fk[:, None])
        print(f"| mean [95 % CI] | | | {fr.mean():.1f} [{rl:.1f}, {rh:.1f}] | {fk.mean():.1f} [{kl:.1f}, {kh:.1f}]% |")
    print(f"\nFinal values: mean over each log's last {window} episodes"
          + (f"; CI: percentile bootstrap of the mean over the {len(data)} seeds ({BOOTSTRAP_RESAMPLES} resamples, seed 0)."
             if len(data) > 1 else "."))


if __name__ == "__main__":
    try:
        main()
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)

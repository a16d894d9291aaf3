#!/usr/bin/python3
"""Time series of a docksim run's episodes, drawn from the CSV files `docksim report` writes:
per episode (thin lines, one colour per episode) and over episodes (the mean, black, and the
10-90 % band of the episodes still running at each step). Three PNGs:

    PREFIX_state.png     distance to goal, cross-track, heading (and pitch) error, contacts, and
                         how many episodes are still running (what the means are over)
    PREFIX_commands.png  one panel per thruster command cmd_*
    PREFIX_rewards.png   the step reward and one panel per reward term r_*

    plot_timeseries.py --series timeseries.csv --stats timeseries_stats.csv --out-prefix PREFIX

timeseries.csv: episode,step,t,<quantity>...; timeseries_stats.csv: step,t,n,<quantity>_mean,
<quantity>_p10,<quantity>_p90 ... (report_timeseries.h says what each quantity is). The script
only draws: every number comes from those files. Bad input: one message on stderr, exit status 2.
Runs headless (Agg backend); needs /usr/bin/python3 with numpy and matplotlib.
"""
import argparse
import csv
import math
import os
import sys

os.environ.setdefault("MPLBACKEND", "Agg")

LABELS = {
    "distance_m": "distance to goal [m]",
    "cross_track_m": "cross-track error [m]",
    "heading_error_rad": "|heading error| [rad]",
    "pitch_error_rad": "|pitch error| [rad]",
    "contacts": "contact onsets so far",
    "contact_impulse_Ns": "contact impulse per step [N s]",
    "reward": "step reward",
}


class InputError(Exception):
    pass


def read_table(path, first):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"{path}: cannot open file ({e.strerror})")
    if not rows or rows[0][:len(first)] != first:
        raise InputError(f"{path}:1: expected a header starting with {','.join(first)}")
    header, data = rows[0], []
    for n, cells in enumerate(rows[1:], 2):
        if len(cells) != len(header):
            raise InputError(f"{path}:{n}: wrong number of columns (got {len(cells)}, expected {len(header)})")
        try:
            data.append([float(c) for c in cells])
        except ValueError:
            raise InputError(f"{path}:{n}: expected numbers")
    if not data:
        raise InputError(f"{path}: no rows")
    return header, data


def draw(plt, np, names, series_h, series, stats_h, stats, out, title):
    cols = 2 if len(names) > 1 else 1
    rows = math.ceil(len(names) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 2.6 * rows + 0.6), dpi=110, squeeze=False)
    ep_col, t_col = series_h.index("episode"), series_h.index("t")
    episodes = sorted(set(int(r[ep_col]) for r in series))
    cmap = plt.get_cmap("tab10" if len(episodes) <= 10 else "viridis")
    st_t = stats[:, stats_h.index("t")]
    for i, name in enumerate(names):
        ax = axes[i // cols][i % cols]
        ax.set_xlabel("time [s]")
        ax.grid(True, alpha=0.3)
        if name == "n":  # how many episodes each step's mean and band are over
            ax.step(st_t, stats[:, stats_h.index("n")], where="post", color="black", lw=1.5)
            ax.set_ylabel("episodes running")
            ax.set_ylim(0, len(episodes) * 1.05)
            continue
        q = series_h.index(name)
        for j, ep in enumerate(episodes):
            rows_ep = series[series[:, ep_col] == ep]
            colour = cmap(j % 10) if len(episodes) <= 10 else cmap(j / max(len(episodes) - 1, 1))
            ax.plot(rows_ep[:, t_col], rows_ep[:, q], lw=0.8, alpha=0.55, color=colour)
        mean = stats[:, stats_h.index(name + "_mean")]
        lo, hi = stats[:, stats_h.index(name + "_p10")], stats[:, stats_h.index(name + "_p90")]
        ax.fill_between(st_t, lo, hi, color="0.3", alpha=0.18, lw=0, label="10-90 % of episodes")
        ax.plot(st_t, mean, color="black", lw=1.8, label=f"mean of {len(episodes)} episodes")
        ax.set_ylabel(LABELS.get(name, name + (" (command, -1..1)" if name.startswith("cmd_") else "")))
        if i == 0:
            ax.legend(loc="upper right", fontsize=7)
    for i in range(len(names), rows * cols):
        axes[i // cols][i % cols].set_visible(False)
    fig.suptitle(title)
    fig.tight_layout()
    tmp = f"{out}.tmp{os.getpid()}.png"
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--series", required=True, help="timeseries.csv (per episode)")
    ap.add_argument("--stats", required=True, help="timeseries_stats.csv (over episodes)")
    ap.add_argument("--out-prefix", required=True, help="PNG files PREFIX_{state,commands,rewards}.png")
    args = ap.parse_args()

    import numpy as np
    import matplotlib.pyplot as plt

    series_h, series = read_table(args.series, ["episode", "step", "t"])
    stats_h, stats = read_table(args.stats, ["step", "t", "n"])
    series, stats = np.asarray(series), np.asarray(stats)
    quantities = series_h[3:]
    for name in quantities:
        if name + "_mean" not in stats_h:
            raise InputError(f"{args.stats}:1: missing column '{name}_mean' (the series has '{name}')")
    commands = [q for q in quantities if q.startswith("cmd_")]
    rewards = [q for q in quantities if q == "reward" or q.startswith("r_")]
    state = [q for q in quantities if q not in commands and q not in rewards] + ["n"]
    groups = (("state", state, "Errors and contacts over time"), ("commands", commands, "Thruster commands over time"),
              ("rewards", rewards, "Step reward and its terms over time"))
    for suffix, names, title in groups:
        if not names:
            raise InputError(f"{args.series}:1: no {suffix} columns")
        draw(plt, np, names, series_h, series, stats_h, stats, f"{args.out_prefix}_{suffix}.png", title)


if __name__ == "__main__":
    try:
        main()
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)

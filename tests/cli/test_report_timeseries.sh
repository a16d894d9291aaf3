#!/usr/bin/env bash
# CLI tests of the report's time series (report_timeseries.h, tools/plot_timeseries.py) and of the
# learning curves' confidence band: values recomputed from the episode CSVs, figures drawn,
# the same run giving the same files, bad input.
# Usage: DOCKSIM=path/to/docksim test_report_timeseries.sh REPO_ROOT
set -u
source "$(dirname "$0")/lib.sh"
probe() { /usr/bin/python3 "$root/tests/render/png_probe.py" "$@"; }
scen="$root/scenarios/paper-2d.yaml"

"$bin" run "$scen" --episodes 3 --out "$tmp/run" > /dev/null 2>&1
check "run 3 episodes" $?
"$bin" report "$tmp/run" --max-snapshots 0 > "$tmp/log.txt" 2>&1
check "report runs" $?
md="$tmp/run/report.md"
for f in state commands rewards; do
  grep -qF "](figures/timeseries_$f.png)" "$md" && [ "$(probe colours "$tmp/run/figures/timeseries_$f.png")" -gt 50 ]
  check "report shows and draws timeseries_$f.png" $?
done
grep -q "^## Time series" "$md" && grep -q "10-90 % band" "$md"
check "report explains the time series" $?
head -1 "$tmp/run/figures/timeseries.csv" | grep -qx \
  "episode,step,t,distance_m,cross_track_m,heading_error_rad,contacts,contact_impulse_Ns,cmd_.*,reward,r_distance,r_thrust,r_align_y,r_align_yaw,r_goal,r_violation"
check "timeseries.csv has the errors, contacts, commands, reward and its terms ($(head -1 "$tmp/run/figures/timeseries.csv"))" $?

# Recompute from the episode CSVs and events.csv: one episode's values, the mean and quantiles.
/usr/bin/python3 - "$tmp/run" "$scen" > "$tmp/recompute.txt" 2>&1 <<'PY'
import csv, math, sys
import numpy as np
run = sys.argv[1]
def table(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return rows[0], [list(map(float, r)) for r in rows[1:]]
eps = []
for n in range(3):
    h, rows = table(f"{run}/episodes/episode_{n:03d}.csv")
    c = {k: i for i, k in enumerate(h)}
    # paper-2d: the station is not yawed (yaw 0), so the heading error is |psi| wrapped.
    eps.append({"distance_m": [math.hypot(r[c["nose_x"]], r[c["nose_y"]]) for r in rows],
                "cross_track_m": [abs(r[c["nose_y"]]) for r in rows],
                "heading_error_rad": [abs(math.remainder(r[c["psi"]], 2 * math.pi)) for r in rows],
                "reward": [r[c["reward"]] for r in rows], "t": [r[c["t"]] for r in rows]})
with open(f"{run}/events.csv") as f:
    ev = list(csv.DictReader(f))
sh, series = table(f"{run}/figures/timeseries.csv")
th, stats = table(f"{run}/figures/timeseries_stats.csv")
bad = 0
for q in ("distance_m", "cross_track_m", "heading_error_rad", "reward"):
    for e, ep in enumerate(eps):
        mine = [r[sh.index(q)] for r in series if r[0] == e]
        if len(mine) != len(ep[q]) or max(abs(a - b) for a, b in zip(mine, ep[q])) > 1e-12:
            print(f"episode {e} {q} differs"); bad += 1
    k = 5
    xs = [ep[q][k] for ep in eps if len(ep[q]) > k]
    row = stats[k]
    for suffix, want in (("_mean", np.mean(xs)), ("_p10", np.percentile(xs, 10)), ("_p90", np.percentile(xs, 90))):
        got = row[th.index(q + suffix)]
        if abs(got - want) > 1e-12 * max(1, abs(want)):
            print(f"step {k} {q}{suffix}: {got} != {want}"); bad += 1
    print(f"{q} at step {k} (t = {row[1]} s): mean {row[th.index(q + '_mean')]:.6f} recomputed {np.mean(xs):.6f}")
for e, ep in enumerate(eps):
    onsets = sorted(float(r["t"]) for r in ev if r["event"] == "contact" and int(r["episode"]) == e)
    want = [sum(1 for o in onsets if o <= t) for t in ep["t"]]
    mine = [r[sh.index("contacts")] for r in series if r[0] == e]
    if mine != want:
        print(f"episode {e} contacts differ"); bad += 1
n_last = [sum(1 for ep in eps if len(ep["t"]) > k) for k in range(len(stats))]
if [r[2] for r in stats] != n_last:
    print("n differs"); bad += 1
sys.exit(1 if bad else 0)
PY
check "time series equal the values recomputed from the episode CSVs ($(tr '\n' ';' < "$tmp/recompute.txt"))" $?

"$bin" report "$tmp/run" --max-snapshots 0 --out "$tmp/again" > /dev/null 2>&1
for f in timeseries.csv timeseries_stats.csv timeseries_state.png timeseries_commands.png timeseries_rewards.png; do
  cmp -s "$tmp/run/figures/$f" "$tmp/again/figures/$f"
  check "the same run gives a byte-identical $f" $?
done

# --- bad input: a malformed episode file is named with its line, and nothing is written
cp -r "$tmp/run" "$tmp/bad" && rm -rf "$tmp/bad/figures" "$tmp/bad/report.md"
sed -i '4s/^[^,]*,/oops,/' "$tmp/bad/episodes/episode_001.csv"
expect_error "report: malformed episode CSV" "episode_001.csv:4:1" "$bin" report "$tmp/bad"
[ ! -e "$tmp/bad/report.md" ] && [ ! -e "$tmp/bad/figures" ]
check "a failed report writes nothing" $?
plot="$root/tools/plot_timeseries.py"
printf 'episode,step\n0,0\n' > "$tmp/short.csv"
expect_error "plot_timeseries: bad header" "short.csv:1: expected a header starting with episode,step,t" \
  /usr/bin/python3 "$plot" --series "$tmp/short.csv" --stats "$tmp/run/figures/timeseries_stats.csv" --out-prefix "$tmp/never"
[ -z "$(ls "$tmp" | grep never)" ]
check "plot_timeseries writes nothing on bad input" $?

# --- learning curves over seeds: a 95 % bootstrap interval of the mean, seeded
/usr/bin/python3 - "$tmp/train" <<'PY'
import os, random, sys
for seed in range(4):
    d = os.path.join(sys.argv[1], f"seed_{seed}")
    os.makedirs(d, exist_ok=True)
    rnd = random.Random(seed)
    with open(os.path.join(d, "train_log.csv"), "w") as f:
        f.write("step,episode,return,length,success\n")
        for ep in range(200):
            f.write(f"{100 * (ep + 1)},{ep},{ep * 10 + seed * 100 + rnd.gauss(0, 50):.2f},100,{int(rnd.random() < ep / 200)}\n")
PY
lc="$root/tools/plot_learning_curves.py"
/usr/bin/python3 "$lc" --out "$tmp/lc1.png" "$tmp"/train/seed_*/train_log.csv > "$tmp/lc1.txt" && \
  /usr/bin/python3 "$lc" --out "$tmp/lc2.png" "$tmp"/train/seed_*/train_log.csv > "$tmp/lc2.txt"
check "learning curves of 4 seeds" $?
cmp -s "$tmp/lc1.txt" "$tmp/lc2.txt" && cmp -s "$tmp/lc1.png" "$tmp/lc2.png"
check "the bootstrap band is seeded: the same logs give the same table and picture" $?
# The interval of the final return lies inside the seeds' range and around the mean.
/usr/bin/python3 - "$tmp/lc1.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
finals = [float(m) for m in re.findall(r"^\| seed_\d \| 200 \| 20000 \| ([-\d.]+) \|", text, re.M)]
m = re.search(r"^\| mean \[95 % CI\] \| \| \| ([-\d.]+) \[([-\d.]+), ([-\d.]+)\]", text, re.M)
mean, lo, hi = map(float, m.groups())
ok = len(finals) == 4 and min(finals) <= lo < mean < hi <= max(finals) and abs(mean - sum(finals) / 4) < 0.06
sys.exit(0 if ok else 1)
PY
check "the final return's 95 % CI lies inside the seeds' range, around their mean ($(grep 'CI\]' "$tmp/lc1.txt"))" $?
# --- report over a parent of training directories (a sweep's OUT/<scenario>/<algo>/seed_*): one
# figure per directory holding seed_*/train_log.csv, found up to 3 levels down
mkdir -p "$tmp/exp/task/algo_a" "$tmp/exp/task/algo_b"
cp -r "$tmp"/train/seed_0 "$tmp"/train/seed_1 "$tmp/exp/task/algo_a/"
cp -r "$tmp"/train/seed_2 "$tmp"/train/seed_3 "$tmp/exp/task/algo_b/"
"$bin" report "$tmp/exp" > "$tmp/exp.txt" 2>&1
check "report of a parent of training directories" $?
md="$tmp/exp/report.md"
grep -q "^### task/algo_a$" "$md" && grep -q "^### task/algo_b$" "$md" \
  && grep -qF "](figures/learning_curves_task_algo_a.png)" "$md" && grep -qF "](figures/learning_curves_task_algo_b.png)" "$md" \
  && [ "$(probe colours "$tmp/exp/figures/learning_curves_task_algo_b.png")" -gt 50 ] \
  && [ "$(grep -c "^| mean \[95 % CI\] |" "$md")" -eq 2 ] && grep -q "^| seed_3 | 200 |" "$md"
check "one learning-curve figure and table per method directory, with the seeds' CI" $?
finish "report time series tests"

#!/usr/bin/env bash
# docksim sweep through the binary, local executor: bad input (file:line:col, exit 2, nothing
# written), a sweep to the end with its aggregate (the score matrices read by numpy, rliable's
# point estimates recomputed with scipy), idempotent reruns, a kill and a restart that loses
# nothing, two executors on one directory running every cell once, --status, the Slurm script
# (--dry-run), and the messages for a missing sbatch or mpirun.
# Usage: DOCKSIM=path/to/docksim test_sweep_cli.sh REPO_ROOT
set -u
source "$(dirname "$0")/../cli/lib.sh"
py=${DOCKSIM_PYTHON:-/usr/bin/python3}
here=$(cd "$(dirname "$0")" && pwd)

# A sweep file in $tmp: 1 scenario x 2 algorithms x 2 seeds, toy budgets; $1 = its out, $2 = steps
sweep_file() {
  cat > "$tmp/$3.yaml" <<EOF
name: $3
out: $1
scenarios: [paper-2d]
algorithms: [ppo, td3]
configs:
  toy: {set: ["ppo.hidden_sizes=[16]", "td3.hidden_sizes=[16]", ppo.n_steps=64, ppo.batch_size=32,
              td3.learning_starts=50, td3.batch_size=16]}
seeds: 2
train: {steps: $2, set: [train.threads=1, train.eval_every=100, train.eval_episodes=1, train.checkpoint_every=100]}
eval: {protocol: full, episodes: 2}
aggregate: {bootstrap: 200}
EOF
}
trained() { local n; n=$(grep -c ",$2,[0-9]*,train_start," "$1/sweep_events.csv" 2>/dev/null); echo "${n:-0}"; }
resumed() { local n; n=$(grep -c ",$2,[0-9]*,train_resume," "$1/sweep_events.csv" 2>/dev/null); echo "${n:-0}"; }
cells="paper-2d/ppo/toy/seed_0 paper-2d/td3/toy/seed_0 paper-2d/ppo/toy/seed_1 paper-2d/td3/toy/seed_1"

# ---- bad input: one message with file:line:col, exit status 2, nothing written ----------------------
printf 'scenarios: [paper-2d]\nalgorithms: [ppo]\nseeds: 1\nout: %s\ntrain: {stepz: 5}\n' "$tmp/bad_out" > "$tmp/bad.yaml"
expect_error "unknown key" "$tmp/bad.yaml:5:9: train.stepz: unknown key (did you mean 'steps'?)" "$bin" sweep "$tmp/bad.yaml"
printf 'scenarios: [paper-2d]\nalgorithms: [ppo]\nseeds: 1\nout: %s\ntrain: {set: ["ppo.gama=0.9"]}\n' "$tmp/bad_out" > "$tmp/bad2.yaml"
expect_error "unknown config key" "$tmp/bad2.yaml:5:15: ppo.gama: unknown key (did you mean 'ppo.gamma'?)" "$bin" sweep "$tmp/bad2.yaml"
printf 'scenarios: [paper-2d\n' > "$tmp/bad3.yaml"
expect_error "syntax error" "$tmp/bad3.yaml:2:1: YAML syntax error" "$bin" sweep "$tmp/bad3.yaml"
expect_error "missing file" "$tmp/none.yaml: cannot open file" "$bin" sweep "$tmp/none.yaml"
expect_error "bad executor" "--executor must be local, mpi or slurm (got 'pbs')" "$bin" sweep "$tmp/bad.yaml" --executor pbs
sweep_file "$tmp/bad_out" 100 opts
expect_error "slurm option with local" "--partition applies to --executor slurm only" "$bin" sweep "$tmp/opts.yaml" --partition gpu
check "nothing written for bad input" "$([ ! -e "$tmp/bad_out" ]; echo $?)"

# ---- a sweep to the end: every cell trained once and evaluated, then aggregated --------------------
out=$tmp/a
sweep_file "$out" 200 a
"$bin" sweep "$tmp/a.yaml" --jobs 2 > "$tmp/a.txt" 2>&1
check "sweep exit status" $?
for c in $cells; do
  check "$c evaluated" "$([ -f "$out/$c/eval_full.json" ] && [ -f "$out/$c/policy.npz" ]; echo $?)"
  check "$c trained once" "$([ "$(trained "$out" "$c")" = 1 ]; echo $?)"
done
grep -q "sweep a: 4/4 cells done" "$tmp/a.txt"; check "progress line" $?
for f in results.md aggregate.json scores.npz scores/ppo.csv scores/td3.csv runs.csv; do
  check "aggregate/$f" "$([ -s "$out/aggregate/$f" ]; echo $?)"
done
check "figures drawn" "$([ -s "$out/aggregate/figures/performance_profile.png" ] && [ -s "$out/aggregate/figures/learning_paper-2d_ppo.png" ]; echo $?)"
"$py" "$here/check_rliable.py" "$out/aggregate" > "$tmp/rliable.txt" 2>&1
check "rliable's point estimates from the exported matrices (scipy, numpy)" $?
cat "$tmp/rliable.txt"
grep -q "| ppo | 2 | " "$out/aggregate/results.md"; check "results table" $?
# docksim compare: the sweep's two methods as two sources; its POI pairs are the sweep's own.
"$bin" compare "PPO=$out:ppo" "TD3=$out:td3" --out "$tmp/cmp" --bootstrap 200 > "$tmp/cmp.txt" 2>&1
check "compare exit status" $?
check "compare.md and the figures" "$([ -s "$tmp/cmp/compare.md" ] && [ -s "$tmp/cmp/figures/probability_of_improvement.png" ]; echo $?)"
"$py" - "$out/aggregate/aggregate.json" "$tmp/cmp/compare.json" <<'PY'
import json, sys
a, c = (json.load(open(f)) for f in sys.argv[1:3])
poi = lambda j, x, y: next(p["point"] for p in j["probability_of_improvement"] if p["x"] == x and p["y"] == y)
assert abs(poi(a, "ppo", "td3") - poi(c, "PPO", "TD3")) < 1e-12, (poi(a, "ppo", "td3"), poi(c, "PPO", "TD3"))
PY
check "compare's P(PPO > TD3) is the sweep's P(ppo > td3)" $?
expect_error "compare: one method" "sources: At least 2 required" "$bin" compare "PPO=$out:ppo" --out "$tmp/cmp2"
expect_error "compare: missing scores" "nope.csv: T: cannot open file" "$bin" compare "PPO=$out:ppo" "T=$out:nope" --out "$tmp/cmp2"
check "compare writes nothing for bad input" "$([ ! -e "$tmp/cmp2" ]; echo $?)"

# ---- the aggregate of varied scores (fabricated evaluations: 2 tasks x 3 methods x 5 seeds) -----------
fout=$tmp/f
cat > "$tmp/f.yaml" <<EOF
scenarios: [paper-2d, pyramid-3d]
algorithms: [ppo, td3, sac]
seeds: 5
out: $fout
eval: {episodes: 20}
aggregate: {bootstrap: 300, seed: 3}
EOF
"$py" - "$fout" <<'EOF'
import json, os, random, sys
random.seed(1)
for task in ("paper-2d", "pyramid-3d"):
    for m, skill in (("ppo", 0.8), ("td3", 0.5), ("sac", 0.3)):
        for s in range(5):
            d = os.path.join(sys.argv[1], task, m, "default", f"seed_{s}")
            os.makedirs(d)
            docked = sum(random.random() < skill for _ in range(20))
            run = {"episodes": 20, "docked": docked, "success_rate": docked / 20, "mean_steps_to_goal": 40 + s,
                   "mean_return": 1000.0 * docked, "std_return": 10.0, "mean_contacts": 1.0, "mean_energy_Ns": 5.0}
            json.dump({"runs": [run]}, open(os.path.join(d, "eval_full.json"), "w"))
            with open(os.path.join(d, "train_log.csv"), "w") as f:
                f.write("step,episode,return,length,success,steps_per_s,wall_time_s\n100,1,0,100,0,50,2\n")
            with open(os.path.join(d, "eval_log.csv"), "w") as f:
                f.write("step,episodes,success_rate,mean_return,std_return,mean_steps_to_goal,mean_length\n"
                        f"50,10,{random.random():.1f},0,0,nan,50\n100,10,{docked / 20},0,0,nan,50\n")
EOF
"$bin" sweep "$tmp/f.yaml" --aggregate > "$tmp/f.txt" 2>&1
check "aggregate of fabricated cells" $?
"$py" "$here/check_rliable.py" "$fout/aggregate" > "$tmp/rliable_f.txt" 2>&1
check "rliable's metrics of varied scores (scipy, numpy)" $?
cat "$tmp/rliable_f.txt"
# ... and the check is real: an interval a third as wide (about a 60 % one) is caught
cp -r "$fout/aggregate" "$tmp/narrow"
"$py" - "$tmp/narrow/aggregate.json" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
e = j["aggregate"]["td3"]["iqm"]
e["low"], e["high"] = e["point"] - (e["point"] - e["low"]) / 3, e["point"] + (e["high"] - e["point"]) / 3
json.dump(j, open(sys.argv[1], "w"))
EOF
"$py" "$here/check_rliable.py" "$tmp/narrow" > "$tmp/rliable_n.txt" 2>&1
rc=$?
check "a too narrow interval fails the rliable check" "$([ $rc = 1 ] && grep -q '^td3 iqm: interval' "$tmp/rliable_n.txt"; echo $?)"
check "matrices 5 runs x 2 tasks" "$("$py" -c "import numpy as np; z = np.load('$fout/aggregate/scores.npz'); assert sorted(z.files) == ['ppo', 'sac', 'td3'] and z['ppo'].shape == (5, 2)"; echo $?)"

# ---- run again: nothing trained or evaluated anew -------------------------------------------------
before=$(stat -c %Y.%N "$out"/paper-2d/*/toy/seed_*/eval_full.json | md5sum)
"$bin" sweep "$tmp/a.yaml" --jobs 2 > "$tmp/a2.txt" 2>&1
check "rerun exit status" $?
for c in $cells; do check "$c not trained again" "$([ "$(trained "$out" "$c")" = 1 ] && [ "$(resumed "$out" "$c")" = 0 ]; echo $?)"; done
check "evaluations untouched" "$([ "$(stat -c %Y.%N "$out"/paper-2d/*/toy/seed_*/eval_full.json | md5sum)" = "$before" ]; echo $?)"
"$bin" sweep "$tmp/a.yaml" --status > "$tmp/status.txt" 2>&1
grep -q "| 3 | paper-2d/td3/toy/seed_1 | done | 200/200 |" "$tmp/status.txt"; check "--status table" $?
"$bin" sweep "$tmp/a.yaml" --aggregate > "$tmp/agg.txt" 2>&1
grep -q "4 of 4 cells finished" "$tmp/agg.txt"; check "--aggregate" $?

# ---- the cells must be those of the sweep file that made them --------------------------------------
sed 's/steps: 200/steps: 300/' "$tmp/a.yaml" > "$tmp/a_changed.yaml"
expect_error "changed sweep" "sweep_cell.json: steps: the cell was run with another setting (got 300, recorded 200)" \
  "$bin" sweep "$tmp/a_changed.yaml"

# ---- kill -9 in the middle, then restart: the interrupted cells resume, nothing is lost ----------------
out=$tmp/k
sweep_file "$out" 6000 k
"$bin" sweep "$tmp/k.yaml" --jobs 2 > "$tmp/k1.txt" 2>&1 &
pid=$!
for _ in $(seq 600); do  # until both running cells have a checkpoint
  [ "$(ls "$out"/paper-2d/*/toy/seed_0/checkpoint.npz 2>/dev/null | wc -l)" = 2 ] && break
  sleep 0.1
done
kill -KILL $pid
wait $pid 2>/dev/null
for _ in $(seq 100); do  # the cells, told by the kernel that their parent died, checkpoint and end
  pgrep -f -- "$out" > /dev/null || break
  sleep 0.1
done
check "no process left behind" "$(! pgrep -f -- "$out" > /dev/null; echo $?)"
check "nothing evaluated before the kill" "$([ ! -f "$out/paper-2d/ppo/toy/seed_1/eval_full.json" ]; echo $?)"
"$bin" sweep "$tmp/k.yaml" --jobs 2 > "$tmp/k2.txt" 2>&1
check "restart exit status" $?
for c in $cells; do check "$c done after the restart" "$([ -f "$out/$c/eval_full.json" ]; echo $?)"; done
check "interrupted cells resumed from their checkpoints" \
  "$([ "$(resumed "$out" paper-2d/ppo/toy/seed_0)" = 1 ] && [ "$(resumed "$out" paper-2d/td3/toy/seed_0)" = 1 ]; echo $?)"
grep -q "resumed at" "$out/paper-2d/ppo/toy/seed_0/sweep.log"; check "train --resume in the cell's log" $?

# ---- docksim train stopped by SIGTERM (as a sweep cell is): a checkpoint, exit 130, and the
#      resumed run is the straight run bit for bit ------------------------------------------------
targs=(train "$root/scenarios/paper-2d.yaml" --algo ppo --steps 20000 --set "ppo.hidden_sizes=[16]" --set ppo.n_steps=64
       --set ppo.batch_size=32 --set train.threads=1 --set train.eval_every=5000 --set train.eval_episodes=1)
"$bin" "${targs[@]}" --out "$tmp/t_straight" > /dev/null 2>&1
"$bin" "${targs[@]}" --out "$tmp/t_stopped" > "$tmp/t1.txt" 2>&1 &
pid=$!
for _ in $(seq 300); do  # until it has trained a few hundred steps
  [ "$(wc -l < "$tmp/t_stopped/train_log.csv" 2>/dev/null || echo 0)" -gt 3 ] && break
  sleep 0.05
done
kill -TERM $pid
wait $pid
rc=$?
check "SIGTERM: exit status 130 (got $rc)" "$([ $rc = 130 ]; echo $?)"
grep -q "stopped at step" "$tmp/t1.txt"; check "SIGTERM: says where it stopped" $?
stopped_at=$(sed -n 's/.*stopped at step \([0-9]*\).*/\1/p' "$tmp/t1.txt")
check "SIGTERM: stopped before the end (step ${stopped_at:-?})" "$([ -n "$stopped_at" ] && [ "$stopped_at" -lt 20000 ]; echo $?)"
"$bin" "${targs[@]}" --out "$tmp/t_stopped" --resume > /dev/null 2>&1
check "resume after SIGTERM exit status" $?
cmp -s "$tmp/t_straight/policy.npz" "$tmp/t_stopped/policy.npz"; check "stopped + resumed policy = straight policy" $?
cmp -s "$tmp/t_straight/eval_log.csv" "$tmp/t_stopped/eval_log.csv"; check "stopped + resumed evaluations = straight" $?
strip() { cut -d, -f1-5,8- "$1"; }  # without the wall-clock columns
[ "$(strip "$tmp/t_straight/train_log.csv")" = "$(strip "$tmp/t_stopped/train_log.csv")" ]
check "stopped + resumed train log = straight (but the wall clock)" $?

# ---- two executors on one directory at once: every cell once -------------------------------------
out=$tmp/c
sweep_file "$out" 300 c
"$bin" sweep "$tmp/c.yaml" --jobs 1 > "$tmp/c1.txt" 2>&1 &
p1=$!
"$bin" sweep "$tmp/c.yaml" --jobs 1 > "$tmp/c2.txt" 2>&1 &
p2=$!
wait $p1; r1=$?
wait $p2; r2=$?
check "both executors finish" "$([ $r1 = 0 ] && [ $r2 = 0 ]; echo $?)"
for c in $cells; do check "$c trained exactly once by two executors" "$([ "$(trained "$out" "$c")" = 1 ]; echo $?)"; done
check "both executors ran cells" "$([ "$(cut -d, -f7 "$out/sweep_events.csv" | grep '^local' | sort -u | wc -l)" = 2 ]; echo $?)"

# ---- the binary deleted under a running sweep (a rebuild): its cells still run, with the binary the
#      sweep started with (they used to exec "<path> (deleted)" and fail with status 127) ---------------
out=$tmp/d
sweep_file "$out" 200 d
cp "$bin" "$tmp/docksim_copy"
(exec 3< "$tmp/docksim_copy"; rm "$tmp/docksim_copy"; exec /proc/self/fd/3 sweep "$tmp/d.yaml" --jobs 2) > "$tmp/d.txt" 2>&1
check "sweep from a deleted binary: exit status" $?
for c in $cells; do check "$c evaluated by a deleted binary's sweep" "$([ -f "$out/$c/eval_full.json" ]; echo $?)"; done
if command -v mpirun > /dev/null; then  # mpirun is handed a path: a deleted binary is refused, clearly
  cp "$bin" "$tmp/docksim_copy2"
  expect_status 1 "mpi from a deleted binary" "was replaced or deleted after this process started" \
    bash -c "exec 3< '$tmp/docksim_copy2'; rm '$tmp/docksim_copy2'; exec /proc/self/fd/3 sweep '$tmp/d.yaml' --out '$tmp/dm' --executor mpi --jobs 2"
fi

# ---- Slurm: the job script; the messages for missing tools ------------------------------------------
"$bin" sweep "$tmp/a.yaml" --out "$tmp/s" --executor slurm --dry-run --jobs 3 --partition short --time 01:00:00 \
  --mem 2G --sbatch=--account=rl > "$tmp/dry.txt" 2>&1
check "--dry-run exit status" $?
for l in "#SBATCH --array=0-3%3" "#SBATCH --partition=short" "#SBATCH --time=01:00:00" "#SBATCH --mem=2G" \
         "#SBATCH --account=rl" "--cell \"\$SLURM_ARRAY_TASK_ID\"" "--aggregate"; do
  grep -qF -- "$l" "$tmp/dry.txt"; check "dry run has $l" $?
done
check "--dry-run writes nothing" "$([ ! -e "$tmp/s" ]; echo $?)"
expect_error "no sbatch" "sbatch not found on PATH" env PATH=/nonexistent "$bin" sweep "$tmp/a.yaml" --out "$tmp/s" --executor slurm
expect_error "no mpirun" "openmpi-bin" env PATH=/nonexistent "$bin" sweep "$tmp/a.yaml" --out "$tmp/s" --executor mpi
check "nothing written without the tools" "$([ ! -e "$tmp/s" ]; echo $?)"
finish "sweep CLI tests"

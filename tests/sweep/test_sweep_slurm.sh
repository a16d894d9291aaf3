#!/usr/bin/env bash
# docksim sweep --executor slurm on the fixture's one-node cluster (slurm_cluster.sh): the job
# array and the aggregation job go through sbatch and run to completion; every cell is trained
# and evaluated exactly once, each array task has its log, the dependent job aggregates, and
# submitting again finds nothing left to do.
# Usage: DOCKSIM=path/to/docksim test_sweep_slurm.sh REPO_ROOT CLUSTER_DIR
set -u
cluster=${2:?cluster state directory}
source "$(dirname "$0")/../cli/lib.sh"
if [ ! -f "$cluster/env" ]; then
  echo "skipped: no Slurm test cluster in $cluster (slurm_cluster.sh start did not run or was skipped)"
  [ -n "${DOCKSIM_REQUIRE_CLUSTER_TESTS:-}" ] && exit 1
  exit 77
fi
source "$cluster/env"
out=$tmp/sweep
sed "s|^out: .*|out: $out|" "$root/sweeps/tiny.yaml" > "$tmp/tiny.yaml"

"$bin" sweep "$tmp/tiny.yaml" --executor slurm --jobs 2 --time 00:10:00 --mem 1G --cpus-per-task 1 \
  > "$tmp/submit.txt" 2>&1
check "sbatch submission" $?
cat "$tmp/submit.txt"
jobs=$(sed -n 's/.*submitted job array \([0-9]*\) .* aggregate job \([0-9]*\)$/\1,\2/p' "$tmp/submit.txt")
[ -n "$jobs" ]; check "job ids printed" $?
check "array script written" "$([ -f "$out/slurm/array.sbatch" ] && grep -q -- '--array=0-3%2' "$out/slurm/array.sbatch"; echo $?)"

# ---- wait for both jobs to leave the queue (the aggregation runs after the array) -------------
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$jobs" 2>/dev/null)" ] && break
  sleep 0.5
done
check "jobs finished within 300 s" "$([ -z "$(squeue -h -j "$jobs" 2>/dev/null)" ]; echo $?)"
ls "$out/slurm/logs"

# ---- every cell once, a log per array task, the aggregate by the dependent job ----------------
for c in ppo/small/seed_0 td3/small/seed_0 ppo/small/seed_1 td3/small/seed_1; do
  check "$c evaluated" "$([ -f "$out/paper-2d/$c/eval_full.json" ]; echo $?)"
  n=$(grep -c ",paper-2d/$c,[0-9]*,train_start," "$out/sweep_events.csv")
  check "$c trained exactly once (got $n)" "$([ "$n" = 1 ]; echo $?)"
done
check "events name the array tasks" "$(grep -q ',slurm [0-9]*_[0-3],' "$out/sweep_events.csv"; echo $?)"
check "one log per array task" "$([ "$(ls "$out"/slurm/logs/[0-9]*_[0-9]*.out | wc -l)" = 4 ]; echo $?)"
check "aggregated by the dependent job" "$([ -f "$out/aggregate/results.md" ] && ls "$out"/slurm/logs/aggregate_*.out > /dev/null; echo $?)"
grep -q "4 of 4 cells finished" "$out/aggregate/results.md"; check "aggregate of all cells" $?
[ $fail -eq 0 ] || { for f in "$out"/slurm/logs/*; do echo "== $f"; cat "$f"; done; }

# ---- submitting again: nothing left ------------------------------------------------------------
"$bin" sweep "$tmp/tiny.yaml" --executor slurm > "$tmp/again.txt" 2>&1
check "resubmission exit status" $?
grep -q "all 4 cells are done; nothing to submit" "$tmp/again.txt"; check "nothing to submit" $?
finish "slurm sweep tests"

#!/usr/bin/env bash
# MPI on this machine (OpenMPI, localhost; as root through OMPI_ALLOW_RUN_AS_ROOT*):
#   mpirun -n 2 docksim sweep FILE --executor mpi   the ranks share the cells (both run some),
#                                                   every cell is done exactly once, rank 0
#                                                   aggregates
#   docksim sweep FILE --executor mpi --jobs 2      docksim starts mpirun itself
#   mpirun -n 2 docksim train ... --algo ppo        data-parallel PPO: a run stopped halfway and
#                                                   resumed equals one run straight through; TD3
#                                                   and a resume on another number of ranks are
#                                                   refused (exit 2)
# Usage: DOCKSIM=path/to/docksim MPIRUN=path/to/mpirun test_sweep_mpi.sh REPO_ROOT
set -u
source "$(dirname "$0")/../cli/lib.sh"
mpirun=${MPIRUN:-mpirun}
trained() { local n; n=$(grep -c ",$2,[0-9]*,train_start," "$1/sweep_events.csv" 2>/dev/null); echo "${n:-0}"; }
cells="paper-2d/ppo/small/seed_0 paper-2d/td3/small/seed_0 paper-2d/ppo/small/seed_1 paper-2d/td3/small/seed_1"

# ---- the ranks share out a sweep ---------------------------------------------------------------
out=$tmp/m
"$mpirun" -n 2 "$bin" sweep "$root/sweeps/tiny.yaml" --executor mpi --out "$out" > "$tmp/m.txt" 2>&1
check "mpirun sweep exit status" $?
for c in $cells; do
  check "$c evaluated" "$([ -f "$out/$c/eval_full.json" ]; echo $?)"
  check "$c trained exactly once" "$([ "$(trained "$out" "$c")" = 1 ]; echo $?)"
done
check "rank 0 ran cells" "$(grep -q ',mpi rank 0 of 2 on ' "$out/sweep_events.csv"; echo $?)"
check "rank 1 ran cells" "$(grep -q ',mpi rank 1 of 2 on ' "$out/sweep_events.csv"; echo $?)"
check "rank 0 aggregated" "$(grep -q '4 of 4 cells finished' "$out/aggregate/results.md"; echo $?)"
check "one header, from rank 0" "$([ "$(grep -c '^sweep tiny: 4 cells' "$tmp/m.txt")" = 1 ]; echo $?)"
[ $fail -eq 0 ] || cat "$tmp/m.txt"

# ---- started without mpirun: docksim runs mpirun itself ------------------------------------------
out=$tmp/m2
PATH="$(dirname "$mpirun"):$PATH" "$bin" sweep "$root/sweeps/tiny.yaml" --executor mpi --jobs 2 --out "$out" > "$tmp/m2.txt" 2>&1
check "self-launched mpirun exit status" $?
grep -q "starting .*mpirun -n 2" "$tmp/m2.txt"; check "it says it starts mpirun" $?
for c in $cells; do check "$c trained exactly once (self-launched)" "$([ "$(trained "$out" "$c")" = 1 ]; echo $?)"; done

# ---- data-parallel PPO: stop halfway, resume, compare with a straight run ------------------------------
args=(train "$root/scenarios/paper-2d.yaml" --algo ppo --set ppo.n_steps=128 --set ppo.batch_size=32
      --set "ppo.hidden_sizes=[32,32]" --set train.threads=1 --set train.eval_every=400 --set train.eval_episodes=2
      --set train.checkpoint_every=300)
"$mpirun" -n 2 "$bin" "${args[@]}" --steps 1000 --out "$tmp/straight" > "$tmp/p1.txt" 2>&1
check "data-parallel train exit status" $?
grep -q "1000 steps over 2 MPI ranks" "$tmp/p1.txt"; check "it trains over 2 ranks" $?
"$mpirun" -n 2 "$bin" "${args[@]}" --steps 700 --out "$tmp/resumed" > /dev/null 2>&1
"$mpirun" -n 2 "$bin" "${args[@]}" --steps 1000 --out "$tmp/resumed" --resume > /dev/null 2>&1
check "data-parallel resume exit status" $?
cmp -s "$tmp/straight/policy.npz" "$tmp/resumed/policy.npz"; check "resumed policy = straight policy" $?
cmp -s "$tmp/straight/eval_log.csv" "$tmp/resumed/eval_log.csv"; check "resumed evaluations = straight ones" $?
strip() { cut -d, -f1-5,8- "$1"; }  # without the wall-clock columns
[ "$(strip "$tmp/straight/train_log.csv")" = "$(strip "$tmp/resumed/train_log.csv")" ]; check "resumed log = straight log" $?
check "one log row per episode of both ranks" "$([ "$(wc -l < "$tmp/straight/train_log.csv")" -gt 4 ]; echo $?)"
expect_error "another number of ranks" "the run was trained on 2 MPI ranks and resumes only on as many (got 1" \
  "$bin" "${args[@]}" --steps 1200 --out "$tmp/straight" --resume
expect_error "TD3 is not data-parallel" "--algo td3: data-parallel training over MPI ranks (2 here) is implemented for PPO only" \
  "$mpirun" -n 2 "$bin" train "$root/scenarios/paper-2d.yaml" --algo td3 --steps 100 --out "$tmp/td3"
check "one error line, from rank 0" "$([ "$(grep -c '^error:' "$tmp/err.txt")" = 1 ]; echo $?)"
finish "MPI sweep and data-parallel PPO tests"

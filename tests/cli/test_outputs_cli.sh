#!/usr/bin/env bash
# CLI tests of clean outputs (docs/outputs.md): an occupied output directory is refused, --force
# replaces it whole (no stale episodes for render and report to count), a training directory is
# continued only with --resume, a policy evaluates from any working directory and notices a
# changed scenario, and summary.json and eval JSON share one record schema.
# Usage: DOCKSIM=path/to/docksim test_outputs_cli.sh REPO_ROOT
set -u
source "$(dirname "$0")/lib.sh"
scen="$root/scenarios/paper-2d.yaml"
py=${DOCKSIM_PYTHON:-/usr/bin/python3}

# --- run into an occupied directory: refused (nothing touched), --force replaces it whole
"$bin" run "$scen" --episodes 10 --out "$tmp/o" > /dev/null 2>&1
check "run 10 episodes" $?
expect_error "run into an occupied directory" "--out $tmp/o: the directory exists and is not empty: give --force to replace it whole" \
  "$bin" run "$scen" --episodes 2 --out "$tmp/o"
check "the refused run left the 10 episodes" "$([ "$(ls "$tmp/o/episodes" | wc -l)" = 10 ]; echo $?)"
"$bin" run "$scen" --episodes 2 --out "$tmp/o" --force > /dev/null 2>&1
check "run --force" $?
check "--force: 2 episodes, no stale ones" "$([ "$(ls "$tmp/o/episodes" | wc -l)" = 2 ]; echo $?)"
check "--force: no temporary sibling left" "$([ "$(ls "$tmp" | grep -c '^o\.')" = 0 ]; echo $?)"
"$bin" render "$scen" --run "$tmp/o" --out "$tmp/o.png" > "$tmp/render.txt" 2>&1
grep -q "2 trajectories" "$tmp/render.txt"; check "render --run counts 2 episodes" $?
"$bin" report "$tmp/o" > /dev/null 2>&1
grep -q '| episodes | 2 |' "$tmp/o/report.md"; check "report counts 2 episodes" $?
# report --out: its own directory, refused when occupied, replaced with --force
"$bin" report "$tmp/o" --out "$tmp/rep" > /dev/null 2>&1
check "report --out" "$([ -f "$tmp/rep/report.md" ] && [ -d "$tmp/rep/figures" ]; echo $?)"
expect_error "report --out into an occupied directory" "--out $tmp/rep: the directory exists and is not empty" \
  "$bin" report "$tmp/o" --out "$tmp/rep"
"$bin" report "$tmp/o" --out "$tmp/rep" --force > /dev/null 2>&1
check "report --out --force" $?
expect_error "report --out holding the run" "holds the run directory" "$bin" report "$tmp/o" --out "$tmp" --force
check "the run survived" "$([ -f "$tmp/o/summary.json" ]; echo $?)"
# an older docksim's stale file is not counted either: the summary does not list it
cp "$tmp/o/episodes/episode_001.csv" "$tmp/o/episodes/episode_007.csv"
"$bin" render "$scen" --run "$tmp/o" --out "$tmp/o.png" > "$tmp/render.txt" 2>&1
grep -q "2 trajectories" "$tmp/render.txt"; check "render --run ignores an episode file summary.json does not list" $?
mkdir -p "$tmp/mine" && echo precious > "$tmp/mine/notes.txt"
expect_error "--force on a directory docksim did not write" "--force replaces only a docksim output directory" \
  "$bin" run "$scen" --episodes 1 --out "$tmp/mine" --force
check "the user's file is still there" "$(grep -q precious "$tmp/mine/notes.txt"; echo $?)"
expect_error "--force on the working directory" "does not replace the working directory" \
  bash -c "cd '$tmp/o' && '$bin' run '$scen' --episodes 1 --out . --force"

# --- one record schema: summary.json and eval JSON, key for key
"$py" - "$tmp/o/summary.json" <<'PY' 2> "$tmp/err.txt"
import json, sys
j = json.load(open(sys.argv[1]))
r = j["records"][0]
for k in ("run", "episode", "reason", "thrust_impulse_Ns", "thrust_energy_J", "time_s"):
    assert k in r, k
assert "per_episode" not in j and "energy_Ns" not in r and "mean_thrust_energy_J" in j
assert r["thrust_energy_J"] != 0 and r["thrust_impulse_Ns"] > 0
PY
check "summary.json: records with thrust_impulse_Ns and thrust_energy_J $(cat "$tmp/err.txt")" $?

# --- train: an existing run is continued only with --resume, replaced only with --force
mkdir -p "$tmp/work" "$tmp/scen"
sed -e "s|\.\./assets|$root/assets|" "$scen" > "$tmp/scen/p.yaml"
tiny=(--algo td3 --steps 150 --set "td3.hidden_sizes=[16]" --set td3.batch_size=16 --set td3.learning_starts=100
      --set train.eval_episodes=1 --set train.eval_every=0 --set train.threads=1)
(cd "$tmp/work" && "$bin" train ../scen/p.yaml "${tiny[@]}" --out run > /dev/null 2> "$tmp/train_err.txt")
check "train" $?
grep -q "ETA" "$tmp/train_err.txt"; check "train's progress line has an ETA" $?
check "the step count once in the progress line" "$(! grep -q 'step [0-9]*/' "$tmp/train_err.txt"; echo $?)"
expect_error "train into its own run again" "--out run: the directory exists and is not empty: give --force to replace it whole, --resume to continue the training it holds" \
  bash -c "cd '$tmp/work' && '$bin' train ../scen/p.yaml ${tiny[*]} --out run"
(cd "$tmp/work" && "$bin" train ../scen/p.yaml "${tiny[@]/150/200}" --out run --resume > /dev/null 2> "$tmp/err.txt")
check "train --resume continues it" $?
grep -q "train (resumed at 150) 200/200" "$tmp/err.txt"; check "resumed at step 150, to 200 $(tail -c 300 "$tmp/err.txt")" $?
(cd "$tmp/work" && "$bin" train ../scen/p.yaml "${tiny[@]}" --out run --force > /dev/null 2>&1)
check "train --force starts afresh" $?
expect_error "--resume with --force" "--resume and --force: choose one" \
  bash -c "cd '$tmp/work' && '$bin' train ../scen/p.yaml ${tiny[*]} --out run --force --resume"

# a sweep cell: its own files beside the run are neither counted nor removed; what a training
# killed before its first checkpoint left is replaced by --force (the sweep's fresh start)
cell="$tmp/work/cell"
mkdir -p "$cell" && echo '{}' > "$cell/sweep_cell.json" && echo log > "$cell/sweep.log" && : > "$cell/claim.lock"
(cd "$tmp/work" && "$bin" train ../scen/p.yaml "${tiny[@]}" --out cell > /dev/null 2>&1)
check "train into a cell holding only the sweep's files" $?
rm "$cell/checkpoint.npz" && echo stale > "$cell/stale.txt"
(cd "$tmp/work" && "$bin" train ../scen/p.yaml "${tiny[@]}" --out cell --force > /dev/null 2>&1)
check "train --force in a cell" $?
check "--force kept the sweep's files, removed the stale one" \
  "$([ -f "$cell/sweep_cell.json" ] && grep -q log "$cell/sweep.log" && [ -f "$cell/claim.lock" ] && [ ! -e "$cell/stale.txt" ] && [ -f "$cell/checkpoint.npz" ]; echo $?)"

# --- eval from another working directory; a changed scenario is noticed
(cd / && "$bin" eval "$tmp/work/run/policy.npz" --protocol full --episodes 1 --out "$tmp/ev" > /dev/null 2> "$tmp/err.txt")
check "eval POLICY from another working directory $(cat "$tmp/err.txt")" $?
expect_error "eval over an earlier evaluation" "eval_full.json: an earlier evaluation's output: give --force" \
  bash -c "cd / && '$bin' eval '$tmp/work/run/policy.npz' --protocol full --episodes 1 --out '$tmp/ev'"
(cd / && "$bin" eval "$tmp/work/run/policy.npz" --protocol full --episodes 1 --out "$tmp/ev" --force > /dev/null 2>&1)
check "eval --force replaces it" $?
"$bin" run "$tmp/scen/p.yaml" --episodes 1 --out "$tmp/run1" > /dev/null 2>&1
"$py" - "$tmp/ev/eval_full.json" "$tmp/run1/summary.json" <<'PY' 2> "$tmp/err.txt"
import json, sys
e = json.load(open(sys.argv[1]))["runs"][0]["records"][0]
r = json.load(open(sys.argv[2]))["records"][0]
assert set(e) == set(r), set(e) ^ set(r)
PY
check "eval JSON and summary.json records have the same keys $(cat "$tmp/err.txt")" $?
echo "# changed" >> "$tmp/scen/p.yaml"
expect_error "eval on a changed scenario" "p.yaml has changed since the policy was trained (sha256" \
  bash -c "cd / && '$bin' eval '$tmp/work/run/policy.npz' --protocol full --episodes 1 --out '$tmp/ev2'"
mv "$tmp/scen" "$tmp/gone"
expect_error "eval without its scenario" "is not found (from the policy's directory" \
  bash -c "cd / && '$bin' eval '$tmp/work/run/policy.npz' --protocol full --episodes 1 --out '$tmp/ev3'"
# the shipped policy (recorded before relative_to_policy) still finds scenarios/paper-2d.yaml
(cd / && "$bin" eval "$root/assets/policies/paper-2d-ppo.npz" --protocol full --episodes 1 --out "$tmp/ev4" > /dev/null 2> "$tmp/err.txt")
check "eval of the shipped policy from / $(cat "$tmp/err.txt")" $?
expect_error "eval --episodes with the paper protocol" "--episodes: the paper protocol always runs 2 runs x 5 episodes" \
  "$bin" eval "$root/assets/policies/paper-2d-ppo.npz" --scenario "$scen" --episodes 2

# --- a place docksim may not write (a read-only directory): exit status 1 naming the path and the
# system's reason, before any work (no episode run, no table printed), nothing left in it. Root
# ignores permissions, so as root docksim runs as the user nobody (setpriv, util-linux).
ro="$tmp/readonly"
mkdir -p "$ro"
"$bin" run "$scen" --episodes 1 --out "$tmp/ro_src" > /dev/null 2>&1
cp -r "$tmp/ro_src" "$ro/run"  # a run directory, made read-only below
chmod 755 "$tmp"; chmod -R a+rX,a-w "$ro"
find "$ro" | sort > "$tmp/ro_before.txt"
as_user=()
[ "$(id -u)" = 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
if [ "$(id -u)" = 0 ] && ! command -v setpriv > /dev/null; then
  echo "SKIP: read-only directory tests (root without setpriv)"
elif ! "${as_user[@]}" "$bin" validate "$scen" > /dev/null 2>&1; then
  echo "SKIP: read-only directory tests (the user nobody cannot run $bin on $scen: a checkout below a private directory)"
else
  acts=$(ls "$root"/assets/actions/*.csv | head -1)
  expect_status 1 "run into a read-only directory" "--out $ro/o: cannot write in $ro: Permission denied" \
    "${as_user[@]}" "$bin" run "$scen" --episodes 3 --out "$ro/o"
  check "run: no episode ran before the refusal" "$(! grep -q "episode" "$tmp/out.txt"; echo $?)"
  expect_status 1 "eval --out into a read-only directory" "--out $ro/ev/eval_full.json: cannot write in $ro: Permission denied" \
    "${as_user[@]}" "$bin" eval "$root/assets/policies/paper-2d-ppo.npz" --scenario "$scen" --protocol full \
    --episodes 3 --out "$ro/ev"
  check "eval: nothing evaluated before the refusal" "$(! grep -q "docksim eval" "$tmp/out.txt"; echo $?)"
  expect_status 1 "simulate --out into a read-only directory" "--out $ro/t.csv: cannot write in $ro: Permission denied" \
    "${as_user[@]}" "$bin" simulate "$scen" --actions "$acts" --out "$ro/t.csv"
  expect_status 1 "render --out into a read-only directory" "--out $ro/r.png: cannot write in $ro: Permission denied" \
    "${as_user[@]}" "$bin" render "$scen" --out "$ro/r.png"
  expect_status 1 "map --out into a read-only directory" "--out $ro/m.bt: cannot write in $ro: Permission denied" \
    "${as_user[@]}" "$bin" map "$root/scenarios/sonar-2d.yaml" --out "$ro/m.bt"
  expect_status 1 "train --out into a read-only directory" "--out $ro/tr: cannot create it: Permission denied" \
    "${as_user[@]}" "$bin" train "$scen" --algo ppo --steps 256 --out "$ro/tr"
  expect_status 1 "report into a read-only run directory" "$ro/run/report.md: cannot write in $ro/run: Permission denied" \
    "${as_user[@]}" "$bin" report "$ro/run" --scenario "$scen"
  expect_status 1 "a new directory below a read-only one" "--out $ro/a/b/c: cannot write in $ro: Permission denied" \
    "${as_user[@]}" "$bin" run "$scen" --episodes 1 --out "$ro/a/b/c"
  check "nothing was left in the read-only directories" "$(find "$ro" | sort | cmp -s - "$tmp/ro_before.txt"; echo $?)"
  expect_status 1 "--out below a file" "--out $tmp/ro_src/summary.json/x: cannot create it: $tmp/ro_src/summary.json is not a directory" \
    "$bin" run "$scen" --episodes 1 --out "$tmp/ro_src/summary.json/x"
fi
chmod -R u+w "$ro"

finish "output CLI tests"

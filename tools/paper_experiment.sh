#!/usr/bin/env bash
# The paper's experiment under docksim's bore success test (docs/results.md):
#   tools/paper_experiment.sh train [DOCKSIM]   train every run not yet finished (hours; two at a time)
#   tools/paper_experiment.sh eval  [DOCKSIM]   evaluate every trained group (minutes; GROUPS_TO_EVAL="paper-2d/ppo ..." for some)
#   /usr/bin/python3 tools/results_tables.py    the tables of docs/results.md
# Runs go to results/paper-experiment/<scenario>/<algo>/seed_<s>; a finished run (its last
# evaluation at the last step) is skipped, an interrupted one resumed from its checkpoint. Every configuration key is at the default of configs/<algo>.yaml.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:?train or eval}
D=${2:-./build/tools/docksim}
R=results/paper-experiment
train_one() {  # scenario algo seed [steps]
  local out=$R/$1/$2/seed_$3 steps=${4:-100000} resume=()
  # finished: the last periodic evaluation is at the last step (policy.npz alone is also written
  # at checkpoints); interrupted: continue from its checkpoint, bit-identically
  [ "$(tail -n 1 "$out/eval_log.csv" 2>/dev/null | cut -d, -f1)" = "$steps" ] && return 0
  # (no checkpoint: start afresh, replacing what a training killed before its first one left)
  if [ -f "$out/checkpoint.npz" ]; then resume=(--resume); else resume=(--force); fi
  "$D" train "scenarios/$1.yaml" --algo "$2" --seed "$3" --steps "$steps" --set train.threads=1 --out "$out" "${resume[@]}" > /dev/null
}
if [ "$mode" = train ]; then
  jobs=()
  for a in td3 ppo sac; do for s in 0 1 2; do jobs+=("paper-2d $a $s"); done; done
  for s in 0 1 2; do jobs+=("paper-2d-anderlini sac $s"); done
  for j in "${jobs[@]}"; do
    train_one $j &
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
  done
  wait
  # TD3 continued to 2e5 steps: the 1e5 runs, copied and resumed (bit-identical to a 2e5 run).
  for s in 0 1 2; do
    out=$R/paper-2d/td3_2e5/seed_$s
    if [ "$(tail -n 1 "$out/eval_log.csv" 2>/dev/null | cut -d, -f1)" != 200000 ]; then
      mkdir -p "$R/paper-2d/td3_2e5"; rm -rf "$out"; cp -r "$R/paper-2d/td3/seed_$s" "$out"
      "$D" train scenarios/paper-2d.yaml --algo td3 --seed "$s" --steps 200000 --set train.threads=1 --out "$out" --resume > /dev/null &
    fi
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
  done
  wait
elif [ "$mode" = eval ]; then
  for g in ${GROUPS_TO_EVAL:-paper-2d/ppo paper-2d/sac paper-2d/td3 paper-2d/td3_2e5 paper-2d-anderlini/sac}; do
    if ! ls "$R/$g"/seed_*/policy.npz > /dev/null 2>&1; then echo "$R/$g: not trained, skipped" >&2; continue; fi
    for p in last best; do
      "$D" eval "$R/$g" --policy $p --force > /dev/null                                # paper protocol
      "$D" eval "$R/$g" --policy $p --protocol full --episodes 100 --force > /dev/null # 100 starts, IQM + 95% CI
    done
  done
  "$D" eval baseline --scenario scenarios/paper-2d.yaml --out $R/paper-2d/baseline --force > /dev/null
  "$D" eval baseline --scenario scenarios/paper-2d.yaml --protocol full --episodes 100 --out $R/paper-2d/baseline --force > /dev/null
else
  echo "usage: tools/paper_experiment.sh train|eval [DOCKSIM]" >&2
  exit 2
fi

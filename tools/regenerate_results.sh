#!/bin/sh
# Regenerates, from the committed data under results/ alone (no training, no evaluation), every
# table and figure docs/results.md shows, then says whether anything differs from the commit:
#   - each sweep's aggregate (`docksim sweep SWEEP --aggregate`: results.md, aggregate.json,
#     figures/) for every sweep whose aggregate/ is committed;
#   - the comparisons of methods across sweeps (docksim compare -> results/agents/compare-*);
#   - the experiment at a glance, every sweep's cells (tools/experiment_matrix.py -> results/agents/matrix.md);
#   - the paper-experiment tables (tools/results_tables.py) into results/paper-experiment/tables.md;
#   - the robustness table from its eval JSON (tools/robustness.py --table-only);
#   - the second-side check of every success flag (tools/check_final_noses.py: exit 1 if a flag's
#     nose is not in the capture volume).
# docs/results.md quotes these files; a difference after this script means the doc or the data
# moved. Usage: tools/regenerate_results.sh [path/to/docksim]   (default build/tools/docksim)
set -eu
cd "$(dirname "$0")/.."
bin=${1:-build/tools/docksim}
[ -x "$bin" ] || { echo "regenerate_results.sh: $bin: not an executable (build first, or give its path)" >&2; exit 2; }
for sweep in sweeps/*.yaml; do
  out=$(sed -n 's/^out: *//p' "$sweep")
  if [ -n "$out" ] && git ls-files --error-unmatch "$out/aggregate/results.md" > /dev/null 2>&1; then
    echo "== $sweep -> $out/aggregate"
    "$bin" sweep "$sweep" --aggregate > /dev/null
  fi
done
# Methods of different sweeps compared (docksim compare: IQM, probability of improvement, profiles).
# TD3's docksim cells ran on the *-shaped scenarios: the same starts and success test, another
# reward; the authors'-settings cells (TD3, SAC) on paper-2d itself.
echo "== docksim compare -> results/agents/compare-2d"
"$bin" compare PPO=results/agents/ppo "TD3 one-step=results/agents/td3-shaped-2e5" \
  "TD3 3-step=results/agents/td3-shaped-2e5-nstep3" "TD3 authors=results/agents/authors-offpolicy:td3" \
  "SAC authors=results/agents/authors-offpolicy:sac" --task paper-2d-shaped=paper-2d \
  --out results/agents/compare-2d --force > /dev/null
if [ -f results/agents/td3-pyramid-3d-nstep3/aggregate/scores/td3.csv ]; then
  echo "== docksim compare -> results/agents/compare-3d"
  "$bin" compare PPO=results/agents/ppo "TD3 3-step=results/agents/td3-pyramid-3d-nstep3" \
    "SAC authors=results/agents/authors-offpolicy-3d" --task pyramid-3d-shaped=pyramid-3d --out results/agents/compare-3d --force > /dev/null
fi
echo "== tools/experiment_matrix.py -> results/agents/matrix.md"
/usr/bin/python3 tools/experiment_matrix.py > results/agents/matrix.md
echo "== tools/results_tables.py -> results/paper-experiment/tables.md"
/usr/bin/python3 tools/results_tables.py > results/paper-experiment/tables.md
echo "== tools/robustness.py --table-only -> results/robustness/robustness.md"
/usr/bin/python3 tools/robustness.py --table-only > /dev/null
echo "== tools/check_final_noses.py results/agents results/paper-experiment"
if ! noses=$(/usr/bin/python3 tools/check_final_noses.py results/agents results/paper-experiment); then
  echo "$noses" | grep -v " 0 of them with the nose outside" >&2
  echo "regenerate_results.sh: a success flag without the nose in the capture volume (above)" >&2
  exit 1
fi
echo "$noses" | awk '/flagged docked/ {files++; split($2, a, "/"); flagged += a[1]} END {printf "%d eval files, %d flagged docks, every one with the nose in the capture volume\n", files, flagged}'
if git diff --quiet -- results; then
  echo "every regenerated file is identical to the committed one"
else
  echo "differs from the commit:"; git diff --stat -- results
fi

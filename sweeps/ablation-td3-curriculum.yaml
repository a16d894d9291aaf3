# Issue 12's curriculum ablation for TD3: the one-step cell of sweeps/agents-td3-shaped-2e5.yaml
# (docksim's TD3 defaults on scenarios/paper-2d-shaped.yaml, 2e5 steps, 10 seeds, 74.0 % IQM)
# with a start-distance curriculum (agents/README.md): training starts at half the scenario's
# distance, growing linearly to all of it at 1e5 steps; the periodic evaluations, the selection
# rule and the 100 held-out starts (seed 2000) are the scenario's own. Seeds pair with that cell.
#   docksim sweep sweeps/ablation-td3-curriculum.yaml --jobs 2
#   docksim sweep sweeps/ablation-td3-curriculum.yaml --aggregate
name: ablation-td3-curriculum
out: results/agents/td3-shaped-2e5-curriculum
scenarios: [paper-2d-shaped]
algorithms: [td3]
configs:
  curriculum: {set: [train.curriculum_steps=100000, train.curriculum_start=0.5]}
seeds: 10
train:
  steps: 200000
  set: [train.threads=1]
eval:
  protocol: full
  episodes: 100
  policy: best
  seed: 2000
aggregate:
  bootstrap: 10000
  seed: 0

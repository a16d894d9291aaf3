# Issue 12: the domain-randomisation variant of the TD3 cell that docked on every seed
# (sweeps/ablation-td3-nstep.yaml: docksim's TD3 defaults, 3-step targets, docking-axis shaping,
# 2e5 steps, 10 seeds), trained on scenarios/paper-2d-shaped-dr.yaml: per episode a constant
# current of 0-0.4 m/s in any direction and the vehicle's added mass and damping x U[0.8, 1.2].
# Evaluated like every cell on paper-2d-shaped-dr's held-out starts (seed 2000); the robustness
# table (tools/robustness.py) puts its policies in still water, the cross-currents and at +-20 %.
#   docksim sweep sweeps/agents-td3-dr-nstep.yaml --jobs 2
#   docksim sweep sweeps/agents-td3-dr-nstep.yaml --aggregate
name: agents-td3-dr-nstep
out: results/agents/td3-dr-nstep3
scenarios: [paper-2d-shaped-dr]
algorithms: [td3]
configs:
  nstep3: {set: [td3.n_step=3]}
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

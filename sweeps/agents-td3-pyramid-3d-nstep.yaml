# Issue 12: TD3 on the 6-DOF docking pyramid in the setting that docked on every seed in 2D
# (sweeps/ablation-td3-nstep.yaml): docksim's TD3 defaults (configs/td3.yaml), 3-step TD targets
# (td3.n_step = 3), docksim's docking-axis shaping (scenarios/pyramid-3d-shaped.yaml: pyramid-3d
# plus the shaping term, the same success test), 2e5 steps, 10 seeds, the same selection rule
# (policy_best.npz) and 100 held-out starts from seed 2000.
#   docksim sweep sweeps/agents-td3-pyramid-3d-nstep.yaml --jobs 2
#   docksim sweep sweeps/agents-td3-pyramid-3d-nstep.yaml --aggregate
name: agents-td3-pyramid-3d-nstep
out: results/agents/td3-pyramid-3d-nstep3
scenarios: [pyramid-3d-shaped]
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

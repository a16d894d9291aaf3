# Issue 12: SAC on the 6-DOF docking pyramid in the setting of the SAC 3-step cell on paper-2d
# (sweeps/ablation-sac-nstep.yaml) and of TD3's 3D cell (sweeps/agents-td3-pyramid-3d-nstep.yaml):
# docksim's SAC defaults (configs/sac.yaml: batch 256, learned temperature), 3-step TD targets
# (sac.n_step = 3), docksim's docking-axis shaping (scenarios/pyramid-3d-shaped.yaml), 2e5 steps,
# 10 seeds, the same selection rule (policy_best.npz) and 100 held-out starts from seed 2000.
#   docksim sweep sweeps/agents-sac-pyramid-3d-nstep.yaml --jobs 2
#   docksim sweep sweeps/agents-sac-pyramid-3d-nstep.yaml --aggregate
name: agents-sac-pyramid-3d-nstep
out: results/agents/sac-pyramid-3d-nstep3
scenarios: [pyramid-3d-shaped]
algorithms: [sac]
configs:
  nstep3: {set: [sac.n_step=3]}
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

# Issue 12: SAC in the setting where TD3 docked on every seed (sweeps/ablation-td3-nstep.yaml):
# docksim's SAC defaults (configs/sac.yaml: batch 256, learned temperature) on
# scenarios/paper-2d-shaped.yaml, 2e5 steps, 10 seeds, 3-step TD targets (sac.n_step = 3,
# agents/n_step.h), the same selection rule (policy_best.npz) and 100 held-out starts from seed 2000.
# Its one-step pair (the same with sac.n_step = 1) is not run yet.
#   docksim sweep sweeps/ablation-sac-nstep.yaml --jobs 2
#   docksim sweep sweeps/ablation-sac-nstep.yaml --aggregate
name: ablation-sac-nstep
out: results/agents/sac-shaped-2e5-nstep3
scenarios: [paper-2d-shaped]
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

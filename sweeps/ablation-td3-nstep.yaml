# Issue 12's n-step ablation for TD3: the cell of sweeps/agents-td3-shaped-2e5.yaml (docksim's TD3
# defaults on scenarios/paper-2d-shaped.yaml, 2e5 steps, 10 seeds, the same selection rule and 100
# held-out starts from seed 2000) with 3-step TD targets (td3.n_step = 3, agents/n_step.h) instead
# of one-step ones; everything else, seeds included, as there, so seed k pairs with seed k.
#   docksim sweep sweeps/ablation-td3-nstep.yaml --jobs 2
#   docksim sweep sweeps/ablation-td3-nstep.yaml --aggregate
name: ablation-td3-nstep
out: results/agents/td3-shaped-2e5-nstep3
scenarios: [paper-2d-shaped]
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

# Issue 12's wall-less PPO cells: docksim's PPO defaults (configs/ppo.yaml) on the planar task as
# the paper's simulation scored it (scenarios/paper-2d-wallless.yaml: no station walls, the
# paper's open-water success box), 10 seeds, 2e5 environment steps. Selection rule and held-out
# evaluation exactly as sweeps/agents-ppo.yaml (policy_best.npz by the periodic deterministic
# evaluation on derive_seed(seed, 2) starts; 100 held-out episodes from seed 2000).
#   docksim sweep sweeps/agents-ppo-wallless.yaml --out results/agents/ppo-wallless --jobs 2
#   docksim sweep sweeps/agents-ppo-wallless.yaml --out results/agents/ppo-wallless --aggregate
name: agents-ppo-wallless
out: results/agents/ppo-wallless
scenarios: [paper-2d-wallless]
algorithms: [ppo]
configs:
  docksim: {}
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

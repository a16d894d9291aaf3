# Issue 12's TD3 cells: docksim's TD3 defaults (configs/td3.yaml: observation normalisation,
# raw rewards) on paper-2d with docksim's potential-based shaping toward the docking axis
# (scenarios/paper-2d-shaped.yaml: R_continuous + docking_axis shaping, W = 1000; the success test
# is paper-2d's bore), 10 seeds, 2e5 environment steps (the issue's budget; sweeps/agents-td3-shaped.yaml
# is the same at the paper's 1e5: IQM 42.8 %, its training episodes' success still rising at its end). Selection rule and held-out
# evaluation exactly as sweeps/agents-ppo.yaml (policy_best.npz by the periodic deterministic
# evaluation on derive_seed(seed, 2) starts; 100 held-out episodes from seed 2000).
#   docksim sweep sweeps/agents-td3-shaped-2e5.yaml --out results/agents/td3-shaped-2e5 --jobs 2
#   docksim sweep sweeps/agents-td3-shaped-2e5.yaml --out results/agents/td3-shaped-2e5 --aggregate
name: agents-td3-shaped-2e5
out: results/agents/td3-shaped-2e5
scenarios: [paper-2d-shaped]
algorithms: [td3]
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

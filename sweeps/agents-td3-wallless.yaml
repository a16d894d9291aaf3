# Issue 12's TD3 cell in the paper's own world: docksim's TD3 defaults (configs/td3.yaml) on
# paper-2d without the station's walls and with the paper's success box
# (scenarios/paper-2d-wallless.yaml), 10 seeds, 1e5 environment steps (the paper's budget; the
# paper's best row is TD3 in this world: 10/10 docked in 31 steps). Selection rule and held-out
# evaluation exactly as sweeps/agents-ppo.yaml.
#   docksim sweep sweeps/agents-td3-wallless.yaml --jobs 2
#   docksim sweep sweeps/agents-td3-wallless.yaml --aggregate
name: agents-td3-wallless
out: results/agents/td3-wallless
scenarios: [paper-2d-wallless]
algorithms: [td3]
configs:
  docksim: {}
seeds: 10
train:
  steps: 100000
  set: [train.threads=1]
eval:
  protocol: full
  episodes: 100
  policy: best
  seed: 2000
aggregate:
  bootstrap: 10000
  seed: 0

# Issue 12's 1e5-step column for PPO (the paper's budget): docksim's PPO defaults
# (configs/ppo.yaml) on paper-2d with the station's walls and on pyramid-3d, 10 seeds, 1e5
# environment steps — separate runs, not the first half of results/agents/ppo's 2e5 runs (their
# best policy is chosen over the whole run). Selection rule and held-out evaluation exactly as
# sweeps/agents-ppo.yaml.
#   docksim sweep sweeps/agents-ppo-1e5.yaml --jobs 2
#   docksim sweep sweeps/agents-ppo-1e5.yaml --aggregate
name: agents-ppo-1e5
out: results/agents/ppo-1e5
scenarios: [paper-2d, pyramid-3d]
algorithms: [ppo]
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

# Issue 12's authors'-settings PPO cells: the paper authors' PPO2 settings
# (configs/authors-ppo.yaml: stable-baselines 2 defaults, n_steps 128, 4 minibatches x 4 epochs,
# tanh, no normalisation) on paper-2d with the station's walls, 10 seeds, 2e5 environment steps,
# beside docksim's defaults in results/agents/ppo. Selection rule and held-out evaluation exactly
# as sweeps/agents-ppo.yaml.
#   docksim sweep sweeps/agents-authors-ppo.yaml --out results/agents/authors-ppo --jobs 2
#   docksim sweep sweeps/agents-authors-ppo.yaml --out results/agents/authors-ppo --aggregate
name: agents-authors-ppo
out: results/agents/authors-ppo
scenarios: [paper-2d]
algorithms: [ppo]
configs:
  authors: {file: "../configs/authors-{algo}.yaml"}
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

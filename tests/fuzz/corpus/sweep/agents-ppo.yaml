# Issue 12's PPO cells: docksim's PPO defaults (configs/ppo.yaml) on the planar task with the
# station's walls (paper-2d) and on the 6-DOF docking pyramid (pyramid-3d, 5 thrusters), 10 seeds,
# 2e5 environment steps. Selection rule, fixed before the runs: policy_best.npz = the best
# periodic deterministic evaluation during training (every 5000 steps, 10 episodes on starts
# drawn from derive_seed(seed, 2), which training never uses; highest success rate, then highest
# mean return). Held-out evaluation: 100 episodes from the evaluation seed 2000 (starts used
# neither for training nor for selection).
#   docksim sweep sweeps/agents-ppo.yaml --out results/agents/ppo --jobs 1
#   docksim sweep sweeps/agents-ppo.yaml --out results/agents/ppo --aggregate
name: agents-ppo
out: results/agents/ppo
scenarios: [paper-2d, pyramid-3d]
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

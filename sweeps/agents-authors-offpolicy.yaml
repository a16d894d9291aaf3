# Issue 12's authors'-settings TD3 and SAC cells: the paper authors' settings
# (configs/authors-td3.yaml: stable-baselines 2 defaults, lr 3e-4, buffer 50000, batch 128,
# train_freq 100 x 100 gradient steps; configs/authors-sac.yaml: batch 64, buffer 50000; no
# normalisation, one-step targets, the paper's unshaped reward R_continuous) on paper-2d with the
# station's walls, 10 seeds, 2e5 environment steps, beside docksim's settings
# (sweeps/ablation-td3-nstep.yaml, sweeps/ablation-sac-nstep.yaml) and the authors' PPO
# (sweeps/agents-authors-ppo.yaml). Selection rule and held-out evaluation as every other cell.
#   docksim sweep sweeps/agents-authors-offpolicy.yaml --jobs 2
#   docksim sweep sweeps/agents-authors-offpolicy.yaml --aggregate
name: agents-authors-offpolicy
out: results/agents/authors-offpolicy
scenarios: [paper-2d]
algorithms: [td3, sac]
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

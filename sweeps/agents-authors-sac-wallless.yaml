# Issue 12: SAC with the paper authors' settings (configs/authors-sac.yaml) in the paper's wall-less world (scenarios/paper-2d-wallless.yaml: collisions off, docked = the paper's open-water box), the SAC row beside PPO's and TD3's wall-less cells;
# 10 seeds, 2e5 steps, the same network, selection rule (policy_best.npz) and 100 held-out starts
# from seed 2000 as sweeps/agents-authors-offpolicy.yaml.
#   docksim sweep sweeps/agents-authors-sac-wallless.yaml --jobs 2
#   docksim sweep sweeps/agents-authors-sac-wallless.yaml --aggregate
name: agents-authors-sac-wallless
out: results/agents/authors-sac-wallless
scenarios: [paper-2d-wallless]
algorithms: [sac]
configs:
  authors: {file: "../configs/authors-sac.yaml"}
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

# Issue 12: SAC with the paper authors' settings (configs/authors-sac.yaml) in the paper's R_anderlini reward as reconstructed (scenarios/paper-2d-anderlini.yaml; walls, the bore test), the SAC row of the paper's Table II;
# 10 seeds, 2e5 steps, the same network, selection rule (policy_best.npz) and 100 held-out starts
# from seed 2000 as sweeps/agents-authors-offpolicy.yaml.
#   docksim sweep sweeps/agents-authors-sac-anderlini.yaml --jobs 2
#   docksim sweep sweeps/agents-authors-sac-anderlini.yaml --aggregate
name: agents-authors-sac-anderlini
out: results/agents/authors-sac-anderlini
scenarios: [paper-2d-anderlini]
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

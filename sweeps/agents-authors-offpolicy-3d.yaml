# Issue 12: the paper authors' SAC settings (configs/authors-sac.yaml: stable-baselines 2
# defaults, no normalisation, one-step targets) on the 6-DOF docking pyramid with the unshaped
# reward (scenarios/pyramid-3d.yaml), 10 seeds, 2e5 steps: the 3D column of
# sweeps/agents-authors-offpolicy.yaml (SAC first: the experiment has no SAC cell in 3D; TD3 has
# one with docksim's settings — add td3 to algorithms for the authors' TD3 column), with the same
# network, selection rule (policy_best.npz) and 100 held-out starts from seed 2000.
#   docksim sweep sweeps/agents-authors-offpolicy-3d.yaml --jobs 2
#   docksim sweep sweeps/agents-authors-offpolicy-3d.yaml --aggregate
name: agents-authors-offpolicy-3d
out: results/agents/authors-offpolicy-3d
scenarios: [pyramid-3d]
algorithms: [sac]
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

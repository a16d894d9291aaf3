# Issue 12: TD3 and SAC with the paper authors' settings (configs/authors-{td3,sac}.yaml) in the
# paper's wall-less world (scenarios/paper-2d-wallless.yaml: collisions off, docked = the paper's
# open-water box): the off-policy rows beside PPO's wall-less cell (TD3 had only a 1e5, docksim-settings
# cell: sweeps/agents-td3-wallless.yaml);
# 10 seeds, 2e5 steps, the same network, selection rule (policy_best.npz) and 100 held-out starts
# from seed 2000 as sweeps/agents-authors-offpolicy.yaml.
#   docksim sweep sweeps/agents-authors-offpolicy-wallless.yaml --jobs 2
#   docksim sweep sweeps/agents-authors-offpolicy-wallless.yaml --aggregate
name: agents-authors-offpolicy-wallless
out: results/agents/authors-offpolicy-wallless
scenarios: [paper-2d-wallless]
algorithms: [sac, td3]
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

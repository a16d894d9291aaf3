# Issue 12's normalisation ablation for PPO on paper-2d with the station's walls, 10 seeds, 2e5
# environment steps: which part of the gap between docksim's PPO defaults (98.5 % IQM,
# results/agents/ppo) and the authors' PPO2 settings (2.0 %, results/agents/authors-ppo) is the
# observation and reward normalisation? Two cells, each flipping only the two normalisation keys:
#   docksim-unnormalised: configs/ppo.yaml with normalize_obs and normalize_reward off;
#   authors-normalised:   configs/authors-ppo.yaml with both on.
# Selection rule and held-out evaluation exactly as sweeps/agents-ppo.yaml (policy_best.npz by the
# periodic deterministic evaluation on derive_seed(seed, 2) starts; 100 held-out episodes from
# seed 2000).
#   docksim sweep sweeps/agents-ppo-normalisation.yaml --jobs 2
#   docksim sweep sweeps/agents-ppo-normalisation.yaml --aggregate
name: agents-ppo-normalisation
out: results/agents/ppo-normalisation
scenarios: [paper-2d]
algorithms: [ppo]
configs:
  docksim-unnormalised: {set: [ppo.normalize_obs=false, ppo.normalize_reward=false]}
  authors-normalised: {file: "../configs/authors-{algo}.yaml", set: [ppo.normalize_obs=true, ppo.normalize_reward=true]}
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

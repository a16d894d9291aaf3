# SAC with the paper authors' settings (shared/paper/facts.md: their stable_baselines_sac.py,
# stable-baselines 2 defaults): lr 3e-4, buffer 50000, batch 64, 100 random steps, one update
# per step, learned temperature, no observation normalisation.
# Use: docksim train SCENARIO --config configs/authors-sac.yaml

algo: sac
train:
  steps:                     100000               # environment steps in total (paper: 1e5)
  eval_every:                5000                 # steps between deterministic evaluations (0: end only)
  eval_episodes:             10                   # episodes per evaluation (paper: 10)
  checkpoint_every:          10000                # steps between checkpoints (0: end only)
  recent_episodes:           20                   # episodes in the progress line's averages
  curriculum_steps:          0                    # start-distance curriculum: training starts reach the scenario's distance at this step (0: off)
  curriculum_start:          0.5                  # start-distance curriculum: the first training starts' fraction of the scenario's distance to the goal
  threads:                   2                    # worker threads: environments in parallel, twin critics side by side (results do not depend on it)
sac:
  hidden_sizes:              [400, 300, 200, 100] # hidden layers of the policy and both critics (paper)
  activation:                relu                 # hidden activation: relu or tanh (paper: relu)
  learning_rate:             0.0003               # Adam step size: policy, critics, temperature (SB3)
  buffer_size:               50000                # replay capacity (SB2 default)
  batch_size:                64                   # minibatch size (SB2 default)
  learning_starts:           100                  # random steps before learning (SB2 default)
  tau:                       0.005                # Polyak factor of the target critics (SB3)
  gamma:                     0.99                 # discount factor (SB3)
  train_freq:                1                    # environment steps between updates (SB3)
  gradient_steps:            1                    # gradient steps per update (SB3)
  target_update_interval:    1                    # updates between target updates (SB3)
  auto_entropy:              true                 # learn the temperature alpha (SB3 ent_coef auto)
  ent_coef:                  1.0                  # initial alpha if learned (SB3: 1.0), else the fixed alpha
  target_entropy_per_action: -1.0                 # target entropy / dim A (SB3: -1)
  normalize_obs:             false                # no normalisation wrapper (the authors: Monitor only)
  n_step:                    1                    # one-step TD targets (SB2 has no n-step returns)
  reward_scale:              1.0                  # rewards are multiplied by this in the TD target

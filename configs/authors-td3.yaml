# TD3 with the paper authors' settings (shared/paper/facts.md: their stable_baselines_td3.py,
# stable-baselines 2 defaults unless they set a value): lr 3e-4, buffer 50000, batch 128,
# 100 random steps, 100 gradient steps every 100 environment steps, action noise 0.1, no
# observation normalisation. Use: docksim train SCENARIO --config configs/authors-td3.yaml

algo: td3
train:
  steps:                     100000               # environment steps in total (paper: 1e5)
  eval_every:                5000                 # steps between deterministic evaluations (0: end only)
  eval_episodes:             10                   # episodes per evaluation (paper: 10)
  checkpoint_every:          10000                # steps between checkpoints (0: end only)
  recent_episodes:           20                   # episodes in the progress line's averages
  curriculum_steps:          0                    # start-distance curriculum: training starts reach the scenario's distance at this step (0: off)
  curriculum_start:          0.5                  # start-distance curriculum: the first training starts' fraction of the scenario's distance to the goal
  threads:                   2                    # worker threads: environments in parallel, twin critics side by side (results do not depend on it)
td3:
  hidden_sizes:              [400, 300, 200, 100] # hidden layers of the actor and both critics (paper)
  activation:                relu                 # hidden activation: relu or tanh (paper: relu)
  learning_rate:             0.0003               # Adam step size (SB2 default; the authors kept it)
  buffer_size:               50000                # replay capacity (the authors: 50000)
  batch_size:                128                  # minibatch size (SB2 default)
  learning_starts:           100                  # random steps before learning (SB2 default)
  tau:                       0.005                # Polyak factor of the target networks (SB3)
  gamma:                     0.99                 # discount factor (SB3)
  exploration_noise:         0.1                  # std of the Gaussian action noise (paper)
  target_noise:              0.2                  # std of the target policy smoothing noise (SB3)
  target_noise_clip:         0.5                  # target noise clipped to +-this (SB3)
  policy_delay:              2                    # critic updates per actor and target update (SB3)
  train_freq:                100                  # environment steps between updates (SB2 default)
  gradient_steps:            100                  # gradient steps per update (SB2 default)
  normalize_obs:             false                # no normalisation wrapper (the authors: Monitor only)
  n_step:                    1                    # one-step TD targets (SB2 has no n-step returns)
  reward_scale:              1.0                  # rewards are multiplied by this in the TD target

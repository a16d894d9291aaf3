# TD3 on a docksim scenario: every key of the trainer and of td3 with its value and what it is
# (each documented once, in agents/). Written by: docksim train --algo td3 --print-config-yaml
# Use: docksim train SCENARIO --config configs/td3.yaml [--set key=value ...]

algo: td3
train:
  steps:                     100000               # environment steps in total (paper: 1e5)
  eval_every:                5000                 # steps between deterministic evaluations (0: end only)
  eval_episodes:             10                   # episodes per evaluation (paper: 10)
  checkpoint_every:          10000                # steps between checkpoints (0: end only)
  recent_episodes:           20                   # episodes in the progress line's averages
  curriculum_steps:          0                    # start-distance curriculum: training starts reach the scenario's distance at this step (0: off)
  curriculum_start:          0.5                  # start-distance curriculum: the first training starts' fraction of the scenario's distance to the goal
  threads:                   2                    # worker threads (environments in parallel, twin critics side by side); results do not depend on it
td3:
  hidden_sizes:              [400, 300, 200, 100] # hidden layers of the actor and both critics (paper)
  activation:                relu                 # hidden activation: relu or tanh (paper: relu)
  learning_rate:             0.001                # Adam step size, actor and critics (SB3, Spinning Up)
  buffer_size:               1000000              # replay capacity in transitions (SB3, Spinning Up)
  batch_size:                100                  # minibatch size (Spinning Up, SB2; SB3 256)
  learning_starts:           1000                 # steps of uniform random actions before learning
  tau:                       0.005                # Polyak factor of the target networks (SB3)
  gamma:                     0.99                 # discount factor (SB3)
  exploration_noise:         0.1                  # std of the Gaussian action noise (paper)
  target_noise:              0.2                  # std of the target policy smoothing noise (SB3)
  target_noise_clip:         0.5                  # target noise clipped to +-this (SB3)
  policy_delay:              2                    # critic updates per actor and target update (SB3)
  train_freq:                1                    # environment steps between updates (SB3)
  gradient_steps:            1                    # gradient steps per update (SB3)
  normalize_obs:             true                 # running mean/std observation normalisation
  n_step:                    1                    # rewards summed into each TD target, then gamma^n bootstrap (1: one-step)
  reward_scale:              1.0                  # rewards are multiplied by this in the TD target

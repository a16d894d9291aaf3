# PPO on a docksim scenario: every key of the trainer and of ppo with its value and what it is
# (each documented once, in agents/). Written by: docksim train --algo ppo --print-config-yaml
# Use: docksim train SCENARIO --config configs/ppo.yaml [--set key=value ...]

algo: ppo
train:
  steps:                     100000               # environment steps in total (paper: 1e5)
  eval_every:                5000                 # steps between deterministic evaluations (0: end only)
  eval_episodes:             10                   # episodes per evaluation (paper: 10)
  checkpoint_every:          10000                # steps between checkpoints (0: end only)
  recent_episodes:           20                   # episodes in the progress line's averages
  curriculum_steps:          0                    # start-distance curriculum: training starts reach the scenario's distance at this step (0: off)
  curriculum_start:          0.5                  # start-distance curriculum: the first training starts' fraction of the scenario's distance to the goal
  threads:                   2                    # worker threads (environments in parallel, twin critics side by side); results do not depend on it
ppo:
  hidden_sizes:              [400, 300, 200, 100] # hidden layers of the policy mean and value networks (paper)
  activation:                relu                 # hidden activation: relu or tanh (paper: relu; SB3: tanh)
  learning_rate:             0.0003               # Adam step size (SB3)
  n_steps:                   2048                 # steps per environment per rollout (SB3)
  num_envs:                  1                    # environments stepped together
  batch_size:                64                   # minibatch size (SB3)
  n_epochs:                  10                   # passes over each rollout (SB3)
  gamma:                     0.99                 # discount factor (SB3)
  gae_lambda:                0.95                 # GAE lambda (SB3)
  clip_range:                0.2                  # surrogate clip epsilon (SB3)
  clip_range_vf:             0.0                  # value clipping range, 0 = off (SB3)
  ent_coef:                  0.0                  # entropy bonus coefficient (SB3)
  vf_coef:                   0.5                  # value-loss coefficient (SB3)
  max_grad_norm:             0.5                  # global gradient-norm clip (SB3)
  normalize_advantage:       true                 # normalise advantages per minibatch (SB3)
  target_kl:                 0.0                  # early stop when approx KL > 1.5 x this, 0 = off (SB3)
  log_std_init:              0.0                  # initial log std of the Gaussian (SB3)
  normalize_obs:             true                 # running mean/std observations (CleanRL)
  normalize_reward:          true                 # scale rewards by the return std (CleanRL)

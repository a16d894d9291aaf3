# PPO with the paper authors' settings (shared/paper/facts.md: their stable_baselines_ppo2.py,
# stable-baselines 2 PPO2 defaults): 128 steps a rollout, 4 minibatches x 4 epochs, lr 2.5e-4,
# entropy 0.01, the value function clipped like the policy (SB2: cliprange_vf None = cliprange),
# tanh hidden layers (SB2's MlpPolicy; the paper says ReLU), no normalisation wrappers.
# Use: docksim train SCENARIO --config configs/authors-ppo.yaml

algo: ppo
train:
  steps:                     100000               # environment steps in total (paper: 1e5)
  eval_every:                5000                 # steps between deterministic evaluations (0: end only)
  eval_episodes:             10                   # episodes per evaluation (paper: 10)
  checkpoint_every:          10000                # steps between checkpoints (0: end only)
  recent_episodes:           20                   # episodes in the progress line's averages
  curriculum_steps:          0                    # start-distance curriculum: training starts reach the scenario's distance at this step (0: off)
  curriculum_start:          0.5                  # start-distance curriculum: the first training starts' fraction of the scenario's distance to the goal
  threads:                   2                    # worker threads: environments in parallel, twin critics side by side (results do not depend on it)
ppo:
  hidden_sizes:              [400, 300, 200, 100] # hidden layers of the policy mean and value networks (paper)
  activation:                tanh                 # hidden activation (SB2 MlpPolicy: tanh)
  learning_rate:             0.00025              # Adam step size (SB2 PPO2 default)
  n_steps:                   128                  # steps per environment per rollout (SB2 default)
  num_envs:                  1                    # environments stepped together
  batch_size:                32                   # minibatch size: 128 steps / 4 minibatches (SB2 nminibatches 4)
  n_epochs:                  4                    # passes over each rollout (SB2 noptepochs 4)
  gamma:                     0.99                 # discount factor (SB3)
  gae_lambda:                0.95                 # GAE lambda (SB3)
  clip_range:                0.2                  # surrogate clip epsilon (SB3)
  clip_range_vf:             0.2                  # value clipping (SB2: None means the policy clip range)
  ent_coef:                  0.01                 # entropy bonus coefficient (SB2 default)
  vf_coef:                   0.5                  # value-loss coefficient (SB3)
  max_grad_norm:             0.5                  # global gradient-norm clip (SB3)
  normalize_advantage:       true                 # normalise advantages per minibatch (SB3)
  target_kl:                 0.0                  # early stop when approx KL > 1.5 x this, 0 = off (SB3)
  log_std_init:              0.0                  # initial log std of the Gaussian (SB3)
  normalize_obs:             false                # no normalisation wrapper (the authors: Monitor only)
  normalize_reward:          false                # no normalisation wrapper (the authors: Monitor only)

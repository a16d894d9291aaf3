# A sweep to try in a minute: 2 algorithms x 2 seeds on the paper's task, toy budgets (small
# networks, a few hundred steps: the policies learn nothing; this shows the machinery).
#   docksim sweep sweeps/tiny.yaml                         # local, one process per core
#   mpirun -n 2 docksim sweep sweeps/tiny.yaml --executor mpi
#   docksim sweep sweeps/tiny.yaml --executor slurm --dry-run
name: tiny
out: runs/sweeps/tiny
scenarios: [paper-2d]
algorithms: [ppo, td3]
configs:
  small: {set: ["td3.hidden_sizes=[32, 32]", "ppo.hidden_sizes=[32, 32]", td3.learning_starts=100,
                td3.batch_size=32, ppo.n_steps=128, ppo.batch_size=32]}
seeds: 2
train:
  steps: 400
  set: [train.threads=1, train.eval_every=200, train.eval_episodes=2, train.checkpoint_every=200]
eval:
  protocol: full
  episodes: 3
aggregate:
  bootstrap: 500

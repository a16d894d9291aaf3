# The paper's experiment as a sweep (docs/results.md): PPO, TD3 and SAC on the planar task with
# both rewards (R_continuous: paper-2d, R_anderlini: paper-2d-anderlini) and on the docking
# pyramid in 6 DOF (pyramid-3d), each with docksim's defaults (configs/<algo>.yaml) and with
# the paper authors' settings (configs/authors-<algo>.yaml), 10 seeds, 1e5 steps, then 100
# evaluation episodes per run: 3 x 3 x 2 x 10 = 180 cells (roughly 40-80 CPU-hours on the 2-core
# development VM, from the run times in agents/README.md).
#   docksim sweep sweeps/paper.yaml                          # this machine, one cell per core
#   mpirun -n 32 docksim sweep sweeps/paper.yaml --executor mpi
#   docksim sweep sweeps/paper.yaml --executor slurm --partition cpu --time 04:00:00 --mem 4G
#   docksim sweep sweeps/paper.yaml --status                 # where it stands, from any machine
#   docksim sweep sweeps/paper.yaml --aggregate              # OUT/aggregate/results.md, figures, scores.npz
# Every rliable aggregate is over the three tasks: a method is an algorithm with a config set.
name: paper
out: runs/sweeps/paper
scenarios: [paper-2d, paper-2d-anderlini, pyramid-3d]
algorithms: [ppo, td3, sac]
configs:
  docksim: {}
  authors: {file: "../configs/authors-{algo}.yaml"}
seeds: 10
train:
  steps: 100000
  set: [train.threads=1]     # one core per cell: the executors run the cells side by side
eval:
  protocol: full
  episodes: 100
aggregate:
  bootstrap: 2000
  seed: 0

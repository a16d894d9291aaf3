# Issue 12's 3D PPO cell trained again under the free-surface rule (issue 16: a 6-DOF episode ends,
# `surfaced`, when the hull reaches the water's surface; engine/include/docksim/free_surface.h).
# The cell of sweeps/agents-ppo.yaml (results/agents/ppo/pyramid-3d) was trained before that rule,
# in a world where the hull could rise out of the water with full buoyancy, and is kept as it was
# (re-evaluated under the rule). Same settings: docksim's PPO defaults, 10 seeds, 2e5 steps,
# selection rule and held-out evaluation exactly as sweeps/agents-ppo.yaml.
#   docksim sweep sweeps/agents-ppo-pyramid-3d.yaml --jobs 2
#   docksim sweep sweeps/agents-ppo-pyramid-3d.yaml --aggregate
name: agents-ppo-pyramid-3d
out: results/agents/ppo-pyramid-3d
scenarios: [pyramid-3d]
algorithms: [ppo]
configs:
  docksim: {}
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

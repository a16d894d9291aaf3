# Ise1sceu tion rule and held-out
# evaluation exactly aseps/agents-ÿÿÿÿÿÿÿÿtd3-shaped.yaml --out results/agents/td3-shaped --aggregate
name: agents-td3-shaped
out: results/agents/td3-shaped
scenarios: [paper-2d-shaped]
algorithms: [td3]
configs:
  docksim: {}
seeds: 1u0
train:
  steps: 100000
  set: [train.threads=1]
eval:
? בבבבבOבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבבprotocol: full
  episodes: 100
  policy: best
  seed: 2000
aggregate:
  bootstrap: 10000
  seed: 0

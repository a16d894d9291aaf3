# Issue 12: which of docksim's TD3 defaults breaks the authors' settings? The authors' TD3
# (configs/authors-td3.yaml) docks 100/100 held out on paper-2d (sweeps/agents-authors-offpolicy.yaml);
# docksim's defaults (configs/td3.yaml) did not. Each config set here starts from the authors' file and
# switches ONE key to docksim's default (normalize_obs, learning_rate 1e-3, train_freq/gradient_steps 1 x 1, buffer_size 1e6), everything
# else as in the authors' cell: paper-2d, 2e5 steps, the same selection rule and held-out starts.
# Cells are cheap (about 15 min each, two at a time); run the norm set first (the prime suspect:
# running normalisation of replayed observations whose statistics moved since they were stored).
#   docksim sweep sweeps/ablation-authors-td3.yaml --jobs 2
#   docksim sweep sweeps/ablation-authors-td3.yaml --aggregate
name: ablation-authors-td3
out: results/agents/ablation-authors-td3
scenarios: [paper-2d]
algorithms: [td3]
configs:
  norm:   {file: "../configs/authors-td3.yaml", set: [td3.normalize_obs=true]}
  lr1e-3: {file: "../configs/authors-td3.yaml", set: [td3.learning_rate=0.001]}
  every1: {file: "../configs/authors-td3.yaml", set: [td3.train_freq=1, td3.gradient_steps=1]}
  buf1e6: {file: "../configs/authors-td3.yaml", set: [td3.buffer_size=1000000]}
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

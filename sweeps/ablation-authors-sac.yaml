# Issue 12: which of docksim's SAC defaults breaks the authors' settings? The authors' SAC
# (configs/authors-sac.yaml) docks 100/100 held out on paper-2d (sweeps/agents-authors-offpolicy.yaml);
# docksim's defaults (configs/sac.yaml) did not. Each config set here starts from the authors' file and
# switches ONE key to docksim's default (normalize_obs, buffer_size 1e6, batch_size 256), everything
# else as in the authors' cell: paper-2d, 2e5 steps, the same selection rule and held-out starts.
# Cells are cheap (about 15 min each, two at a time); run the norm set first (the prime suspect:
# running normalisation of replayed observations whose statistics moved since they were stored).
#   docksim sweep sweeps/ablation-authors-sac.yaml --jobs 2
#   docksim sweep sweeps/ablation-authors-sac.yaml --aggregate
name: ablation-authors-sac
out: results/agents/ablation-authors-sac
scenarios: [paper-2d]
algorithms: [sac]
configs:
  norm:     {file: "../configs/authors-sac.yaml", set: [sac.normalize_obs=true]}
  buf1e6:   {file: "../configs/authors-sac.yaml", set: [sac.buffer_size=1000000]}
  batch256: {file: "../configs/authors-sac.yaml", set: [sac.batch_size=256]}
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

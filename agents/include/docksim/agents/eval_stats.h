// docksim agents — aggregate statistics over runs (seeds), as rliable (Agarwal et al. 2021):
//   IQM: the interquartile mean, scipy.stats.trim_mean(x, 0.25): sort, drop floor(n/4) values
//        at each end, average the rest (n < 4: the plain mean);
//   CI:  95% percentile bootstrap: `reps` resamples of the n runs with replacement (stratified
//        by task; docksim evaluates one task per call, so the stratum is the whole set), the IQM
//        of each, and the 2.5th and 97.5th percentiles (numpy's linear interpolation).
// Seeded (nn/random.h), so the same scores and seed give the same interval everywhere.
#pragma once

#include <cstdint>
#include <vector>

namespace docksim::agents {

double interquartile_mean(std::vector<double> x);
// numpy.percentile(v, q) with its default linear interpolation; q in [0, 100], v not empty.
double percentile(std::vector<double> v, double q);

struct Interval {
  double estimate = 0, low = 0, high = 0;
  int n = 0;  // values used (NaNs are left out)
};
Interval iqm_bootstrap_ci(const std::vector<double>& x, int reps, std::uint64_t seed, double confidence = 0.95);

}  // namespace docksim::agents

// docksim agents — aggregate performance over tasks, as rliable (Agarwal et al. 2021, "Deep RL at
// the Edge of the Statistical Precipice"; google-research/rliable metrics.py and library.py).
// A score matrix has one row per run (seed) and one column per task (scenario); docksim's
// score is the success rate, already in [0, 1]. With x[n][m] the score of run n on task m:
//   mean:     mean over tasks of the task means
//   median:   median over tasks of the task means (numpy: the two middle ones averaged)
//   IQM:      interquartile mean of all runs × tasks together (scipy trim_mean(x, 0.25, axis=None))
//   optimality gap:  γ - mean(min(x, γ)), γ = 1
//   score distribution (performance profile) at τ: the fraction of all runs × tasks with x > τ
//   probability of improvement P(X > Y): per task the Mann-Whitney U of X's runs against Y's
//            (pairs with x > y, plus half the ties) over n_X n_Y, averaged over tasks
//            (0.5 for a task where both columns are equal)
// Confidence intervals: the stratified bootstrap (rliable's StratifiedBootstrap, percentile
// method): each resample draws, for every task separately, as many runs as there are, with
// replacement; the interval is the 2.5th and 97.5th percentile of the statistic over `reps`
// resamples. Two matrices (probability of improvement) are resampled independently
// (StratifiedIndependentBootstrap). Seeded (nn/random.h): the same scores and seed give the
// same interval everywhere; rliable's own intervals differ only by its random draws.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace docksim::agents {

using ScoreMatrix = Eigen::MatrixXd;  // runs × tasks

double aggregate_mean(const ScoreMatrix& x);
double aggregate_median(const ScoreMatrix& x);
double aggregate_iqm(const ScoreMatrix& x);
double aggregate_optimality_gap(const ScoreMatrix& x, double gamma = 1.0);
double probability_of_improvement(const ScoreMatrix& x, const ScoreMatrix& y);
std::vector<double> score_distribution(const ScoreMatrix& x, const std::vector<double>& taus);

// A statistic with several outputs, its point estimate and percentile interval per output.
struct IntervalEstimates {
  std::vector<double> point, low, high;
};
using Statistic = std::function<std::vector<double>(const ScoreMatrix&)>;
using PairStatistic = std::function<std::vector<double>(const ScoreMatrix&, const ScoreMatrix&)>;
IntervalEstimates stratified_bootstrap(const ScoreMatrix& x, const Statistic& f, int reps, std::uint64_t seed,
                                       double confidence = 0.95);
IntervalEstimates stratified_bootstrap(const ScoreMatrix& x, const ScoreMatrix& y, const PairStatistic& f, int reps,
                                       std::uint64_t seed, double confidence = 0.95);

}  // namespace docksim::agents

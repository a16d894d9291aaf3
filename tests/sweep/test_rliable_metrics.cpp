// rliable's aggregate metrics (agents/include/docksim/agents/rliable_metrics.h) on score matrices small enough to
// compute by hand, and the stratified bootstrap: it resamples runs within each task (a matrix
// whose tasks are constant has no uncertainty, however different the tasks), it is seeded, and
// its interval brackets the point estimate.
#include <gtest/gtest.h>

#include "docksim/agents/rliable_metrics.h"

namespace docksim::agents {
namespace {

ScoreMatrix m(std::initializer_list<std::initializer_list<double>> rows) {
  ScoreMatrix x(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.begin()->size()));
  Eigen::Index r = 0;
  for (const auto& row : rows) {
    Eigen::Index c = 0;
    for (double v : row) x(r, c++) = v;
    ++r;
  }
  return x;
}

TEST(RliableMetrics, MeanMedianIqmOptimalityGapByHand) {
  // 4 runs x 3 tasks; task means 0.25, 0.5, 1.0
  const ScoreMatrix x = m({{0.0, 0.5, 1.0}, {0.0, 0.5, 1.0}, {0.5, 0.5, 1.0}, {0.5, 0.5, 1.0}});
  EXPECT_DOUBLE_EQ(aggregate_mean(x), (0.25 + 0.5 + 1.0) / 3);
  EXPECT_DOUBLE_EQ(aggregate_median(x), 0.5);
  // IQM over all 12 scores: drop the 3 lowest (0, 0, 0.5) and the 3 highest (1, 1, 1): mean of
  // 0.5 x 5 and 1 x 1 = 3.5 / 6
  EXPECT_DOUBLE_EQ(aggregate_iqm(x), 3.5 / 6);
  EXPECT_DOUBLE_EQ(aggregate_optimality_gap(x), 1.0 - 7.0 / 12);
  // the median of an even number of tasks averages the middle two; scores above γ are clipped
  EXPECT_DOUBLE_EQ(aggregate_median(m({{0.2, 0.6}})), 0.4);
  EXPECT_DOUBLE_EQ(aggregate_optimality_gap(m({{1.5, 0.5}})), 1.0 - 0.75);
}

TEST(RliableMetrics, ProbabilityOfImprovementIsMannWhitneyPerTaskAveraged) {
  // task 0: x = {1, 0.5}, y = {0.5, 0}: pairs x > y: (1,.5) (1,0) (.5,0), tie (.5,.5): 3.5 / 4
  // task 1: x = {0, 0}, y = {1, 1}: 0
  const ScoreMatrix x = m({{1.0, 0.0}, {0.5, 0.0}}), y = m({{0.5, 1.0}, {0.0, 1.0}});
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, y), (0.875 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, x), 0.5);
  // different numbers of runs (3 vs 1): x = {0.2, 0.4, 0.6} against y = {0.4}: 1 + 0.5 + 0 over 3
  EXPECT_DOUBLE_EQ(probability_of_improvement(m({{0.6}, {0.4}, {0.2}}), m({{0.4}})), 0.5);
  EXPECT_THROW(probability_of_improvement(m({{0.0, 1.0}}), m({{0.0}})), std::invalid_argument);
}

TEST(RliableMetrics, ScoreDistributionCountsScoresStrictlyAboveTau) {
  const ScoreMatrix x = m({{0.0, 0.5}, {1.0, 0.5}});
  EXPECT_EQ(score_distribution(x, {-0.1, 0.0, 0.5, 0.99, 1.0}), (std::vector<double>{1.0, 0.75, 0.25, 0.25, 0.0}));
}

TEST(RliableMetrics, StratifiedBootstrapResamplesRunsWithinEachTask) {
  // Task 0 always scores 0, task 1 always 1: every stratified resample has exactly one of each per
  // run, so the mean is 0.5 in every resample (an unstratified resample of the 8 scores would not be).
  const ScoreMatrix x = m({{0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}});
  const auto e = stratified_bootstrap(x, [](const ScoreMatrix& s) { return std::vector<double>{aggregate_mean(s)}; },
                                      1000, 7);
  EXPECT_DOUBLE_EQ(e.point[0], 0.5);
  EXPECT_DOUBLE_EQ(e.low[0], 0.5);
  EXPECT_DOUBLE_EQ(e.high[0], 0.5);
}

TEST(RliableMetrics, StratifiedBootstrapIsSeededAndBracketsThePoint) {
  const ScoreMatrix x = m({{0.1, 0.9, 0.3}, {0.4, 0.8, 0.0}, {0.9, 1.0, 0.2}, {0.2, 0.7, 0.6}, {0.5, 0.95, 0.1}});
  const Statistic f = [](const ScoreMatrix& s) {
    return std::vector<double>{aggregate_iqm(s), aggregate_median(s), aggregate_optimality_gap(s)};
  };
  const auto a = stratified_bootstrap(x, f, 2000, 3), b = stratified_bootstrap(x, f, 2000, 3);
  const auto c = stratified_bootstrap(x, f, 2000, 4);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.low[k], b.low[k]);
    EXPECT_EQ(a.high[k], b.high[k]);
    EXPECT_LT(a.low[k], a.high[k]);
    EXPECT_LE(a.low[k], a.point[k]);
    EXPECT_GE(a.high[k], a.point[k]);
  }
  EXPECT_NE(a.low[0], c.low[0]);  // another seed draws other resamples
  // Two matrices, each resampled on its own (probability of improvement)
  const auto p = stratified_bootstrap(
      x, m({{0.0, 0.5, 0.0}, {0.1, 0.6, 0.1}}),
      [](const ScoreMatrix& u, const ScoreMatrix& v) { return std::vector<double>{probability_of_improvement(u, v)}; },
      2000, 5);
  EXPECT_GT(p.point[0], 0.5);
  EXPECT_LE(p.low[0], p.point[0]);
  EXPECT_GE(p.high[0], p.point[0]);
  EXPECT_LE(p.high[0], 1.0);
}

}  // namespace
}  // namespace docksim::agents

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "docksim/current.h"

using namespace docksim;

namespace {

CurrentDef gauss_markov(double mu, double noise) {
  CurrentDef d;
  d.type = CurrentType::kGaussMarkov;
  d.speed = {0.5, -10.0, 10.0, mu, noise};  // wide clamps: the statistics are the OU ones
  d.horizontal_angle = {0.3, -10.0, 10.0, mu, noise};
  d.vertical_angle = {0.0, -10.0, 10.0, mu, noise};
  return d;
}

struct Stats {
  double mean = 0, var = 0, lag1 = 0;
};

Stats speed_stats(const CurrentDef& d, double dt, double duration, std::uint64_t seed) {
  CurrentState s = current_initial(d, seed);
  const long n = std::lround(duration / dt);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (auto& xi : x) {
    current_advance(d, s, dt);
    xi = s.speed;
  }
  Stats st;
  for (double xi : x) st.mean += xi;
  st.mean /= static_cast<double>(n);
  double c1 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    st.var += (x[i] - st.mean) * (x[i] - st.mean);
    if (i > 0) c1 += (x[i] - st.mean) * (x[i - 1] - st.mean);
  }
  st.lag1 = c1 / st.var;
  st.var /= static_cast<double>(n);
  return st;
}

}  // namespace

TEST(Current, ConstantAndNone) {
  CurrentDef d;
  CurrentState s = current_initial(d, 1);
  EXPECT_EQ(current_velocity_W(d, s), Vec3::Zero());
  d.type = CurrentType::kConstant;
  d.velocity_W = Vec3(0.3, -0.1, 0.02);
  current_advance(d, s, 0.1);
  EXPECT_EQ(current_velocity_W(d, s), Vec3(0.3, -0.1, 0.02));
}

// Theory for dx = -mu (x - m) dt + sigma dW: mean m, variance sigma^2 / (2 mu), lag
// correlation exp(-mu dt). Tolerances: 5 standard errors of the estimators over the run
// (the standard error of the variance of an OU process over time T is about
// var * sqrt(2 / (mu T)), of its mean sqrt(2 var / (mu T))).
TEST(Current, GaussMarkovMeanVarianceAndCorrelationMatchTheory) {
  const double mu = 2.0, noise = 0.2, var = noise * noise / (2 * mu), T = 4000.0;
  for (double dt : {0.01, 0.1, 0.5}) {
    Stats st = speed_stats(gauss_markov(mu, noise), dt, T, 42);
    EXPECT_NEAR(st.mean, 0.5, 5 * std::sqrt(2 * var / (mu * T))) << "dt " << dt;
    EXPECT_NEAR(st.var, var, 5 * var * std::sqrt(2 / (mu * T))) << "dt " << dt;
    EXPECT_NEAR(st.lag1, std::exp(-mu * dt), 0.02) << "dt " << dt;
  }
}

TEST(Current, GaussMarkovStaysInsideItsClamps) {
  CurrentDef d = gauss_markov(0.1, 0.5);
  d.speed.min = 0.4;
  d.speed.max = 0.6;
  CurrentState s = current_initial(d, 3);
  double lo = 1e9, hi = -1e9;
  for (int k = 0; k < 100000; ++k) {
    current_advance(d, s, 0.05);
    lo = std::min(lo, s.speed);
    hi = std::max(hi, s.speed);
  }
  EXPECT_GE(lo, 0.4);
  EXPECT_LE(hi, 0.6);
  EXPECT_EQ(lo, 0.4);  // the clamp was reached (noise is large), so the check is not vacuous
  EXPECT_EQ(hi, 0.6);
}

TEST(Current, GaussMarkovIsSeeded) {
  const CurrentDef d = gauss_markov(0.5, 0.1);
  CurrentState a = current_initial(d, 9), b = current_initial(d, 9), c = current_initial(d, 10);
  bool differs = false;
  for (int k = 0; k < 1000; ++k) {
    current_advance(d, a, 0.1);
    current_advance(d, b, 0.1);
    current_advance(d, c, 0.1);
    ASSERT_EQ(a.speed, b.speed);
    ASSERT_EQ(a.horizontal_angle, b.horizontal_angle);
    differs = differs || a.speed != c.speed;
  }
  EXPECT_TRUE(differs);
}

TEST(Current, VelocityFromSpeedAndAngles) {
  CurrentDef d = gauss_markov(0.5, 0.0);
  d.speed.mean = 0.4;
  d.horizontal_angle.mean = std::numbers::pi / 2;  // towards east
  d.vertical_angle.mean = 0.0;
  CurrentState s = current_initial(d, 1);
  Vec3 v = current_velocity_W(d, s);
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.y(), 0.4, 1e-15);
  EXPECT_NEAR(v.z(), 0.0, 1e-15);
}

// initial: uniform — each episode (seed) starts at an independent uniform draw in [min, max]; with
// mu = noise = 0 that current then stays constant. Mean and variance of the draws against U[a, b].
TEST(Current, UniformInitialDrawsAConstantCurrentPerEpisode) {
  CurrentDef d;
  d.type = CurrentType::kGaussMarkov;
  d.speed = {0.2, 0.0, 0.4, 0.0, 0.0, true};
  d.horizontal_angle = {0.0, -std::numbers::pi, std::numbers::pi, 0.0, 0.0, true};
  d.vertical_angle = {0.1, 0.0, 0.5, 0.0, 0.0, false};  // not uniform: at its mean
  const int n = 20000;
  double sum = 0, sum2 = 0, sum_a = 0;
  for (int k = 0; k < n; ++k) {
    CurrentState s = current_initial(d, static_cast<std::uint64_t>(k));
    ASSERT_GE(s.speed, 0.0);
    ASSERT_LE(s.speed, 0.4);
    ASSERT_EQ(s.vertical_angle, 0.1);
    sum += s.speed;
    sum2 += s.speed * s.speed;
    sum_a += s.horizontal_angle;
    if (k < 20) {
      const Vec3 v0 = current_velocity_W(d, s);
      for (int i = 0; i < 100; ++i) current_advance(d, s, 0.01);
      EXPECT_EQ(current_velocity_W(d, s), v0) << "mu = noise = 0: constant within the episode";
      EXPECT_EQ(current_initial(d, static_cast<std::uint64_t>(k)).speed, current_initial(d, static_cast<std::uint64_t>(k)).speed);
    }
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.2, 4 * std::sqrt(0.16 / 12 / n));          // 4 standard errors
  EXPECT_NEAR(var, 0.16 / 12, 0.05 * 0.16 / 12);
  EXPECT_NEAR(sum_a / n, 0.0, 4 * std::numbers::pi / std::sqrt(3.0 * n));
  // The default (at the mean) is unchanged.
  d.speed.uniform_initial = false;
  EXPECT_EQ(current_initial(d, 7).speed, 0.2);
}

// n-step returns (agents/n_step.h, td3.n_step, sac.n_step): the transitions that leave the
// windows by hand — full windows, a terminated and a truncated episode, two environments at
// once —, the windows through a checkpoint, and TD3 and SAC learning the toy task with them.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "docksim/agents/n_step.h"
#include "docksim/agents/sac.h"
#include "docksim/agents/td3.h"
#include "rl_test_util.h"

namespace docksim::agents {
namespace {

using testing::small_config;
using testing::TempDir;
using testing::train_toy;

// One step of N environments with a one-dimensional observation and action.
struct Step {
  nn::Matrix obs, actions, final_obs;
  std::vector<double> rewards;
  std::vector<std::uint8_t> terminated, truncated;
  StepBatch batch() const { return {obs, actions, rewards, terminated, truncated, final_obs, final_obs}; }
};

Step step_of(std::vector<float> obs, std::vector<double> rewards, std::vector<std::uint8_t> term,
             std::vector<std::uint8_t> trunc) {
  const auto N = static_cast<nn::Index>(obs.size());
  Step s{nn::Matrix(1, N), nn::Matrix(1, N), nn::Matrix(1, N), rewards, term, trunc};
  for (nn::Index i = 0; i < N; ++i) {
    s.obs(0, i) = obs[static_cast<std::size_t>(i)];
    s.actions(0, i) = -obs[static_cast<std::size_t>(i)];
    s.final_obs(0, i) = obs[static_cast<std::size_t>(i)] + 1.0f;
  }
  return s;
}

// Every stored transition, keyed by its observation: (action, return, next obs, done, discount).
using Stored = std::map<float, std::tuple<float, float, float, float, float>>;
Stored contents(const ReplayBuffer& rb) {
  Stored out;
  nn::Rng rng(5);
  ReplayBatch b;
  rb.sample(400, rng, b);
  for (nn::Index j = 0; j < 400; ++j)
    out[b.obs(0, j)] = {b.actions(0, j), b.rewards(j), b.next_obs(0, j), b.dones(j), b.discounts(j)};
  return out;
}

TEST(RlNStep, ThreeStepReturnsOfATerminatedEpisodeByHand) {
  // n = 3, γ = 0.5, reward scale 2: rewards 1..5 at t = 0..4, the episode terminates at t = 4.
  NStepWindows w(3, 0.5, 1, 1);
  ReplayBuffer rb(100, 1, 1, true);
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(w.add(step_of({float(t)}, {t + 1.0}, {t == 4}, {0}).batch(), 2.0, rb), 1);
    EXPECT_EQ(rb.size(), std::max(0, t - 1) + (t == 4 ? 2 : 0)) << t;  // one out per step from t = 2, the rest at the end
  }
  EXPECT_EQ(w.pending(), 0);
  const Stored got = contents(rb);
  const Stored want = {
      {0.0f, {-0.0f, 2 * (1 + 0.5 * 2 + 0.25 * 3), 3.0f, 0.0f, 0.125f}},  // full window: s_3, γ³
      {1.0f, {-1.0f, 2 * (2 + 0.5 * 3 + 0.25 * 4), 4.0f, 0.0f, 0.125f}},
      {2.0f, {-2.0f, 2 * (3 + 0.5 * 4 + 0.25 * 5), 5.0f, 1.0f, 0.125f}},  // the episode's end: terminated
      {3.0f, {-3.0f, 2 * (4 + 0.5 * 5), 5.0f, 1.0f, 0.25f}},
      {4.0f, {-4.0f, 2 * 5.0f, 5.0f, 1.0f, 0.5f}},
  };
  EXPECT_EQ(got, want);
}

TEST(RlNStep, ATruncatedEpisodeBootstrapsWithItsShorterHorizonAndEnvironmentsStaySeparate) {
  // n = 4, γ = 0.9, two environments: env 0 is truncated after two steps, env 1 goes on.
  NStepWindows w(4, 0.9, 1, 1);
  ReplayBuffer rb(100, 1, 1, true);
  w.add(step_of({10, 20}, {1, 100}, {0, 0}, {0, 0}).batch(), 1.0, rb);
  w.add(step_of({11, 21}, {2, 200}, {0, 0}, {1, 0}).batch(), 1.0, rb);
  EXPECT_EQ(rb.size(), 2);     // env 0's two transitions
  EXPECT_EQ(w.pending(), 2);   // env 1's two wait
  w.add(step_of({12, 22}, {3, 300}, {0, 0}, {0, 0}).batch(), 1.0, rb);
  w.add(step_of({13, 23}, {4, 400}, {0, 0}, {0, 0}).batch(), 1.0, rb);
  EXPECT_EQ(rb.size(), 3);     // env 1's first window is full; env 0's new one holds two
  EXPECT_EQ(w.pending(), 5);
  const Stored got = contents(rb);
  ASSERT_EQ(got.size(), 3u);
  const auto near = [](float a, double b) { return std::abs(a - b) <= 1e-5 * std::abs(b); };
  const auto [a0, r0, n0, d0, g0] = got.at(10.0f);
  EXPECT_TRUE(near(r0, 1 + 0.9 * 2)) << r0;
  EXPECT_EQ(n0, 12.0f);  // the truncated episode's last observation
  EXPECT_EQ(d0, 0.0f);   // truncation bootstraps
  EXPECT_TRUE(near(g0, 0.81));
  const auto [a1, r1, n1, d1, g1] = got.at(11.0f);
  EXPECT_TRUE(near(r1, 2.0));
  EXPECT_TRUE(near(g1, 0.9));
  const auto [a2, r2, n2, d2, g2] = got.at(20.0f);
  EXPECT_TRUE(near(r2, 100 + 0.9 * 200 + 0.81 * 300 + 0.729 * 400)) << r2;
  EXPECT_EQ(n2, 24.0f);
  EXPECT_EQ(d2, 0.0f);
  EXPECT_TRUE(near(g2, 0.6561));
}

TEST(RlNStep, WindowsContinueThroughACheckpoint) {
  for (const int pending_steps : {0, 2}) {
    NStepWindows straight(3, 0.7, 1, 1), saved(3, 0.7, 1, 1);
    ReplayBuffer ra(100, 1, 1, true), rb(100, 1, 1, true);
    // pending_steps = 0: every window empty at the checkpoint (an episode ended just before).
    const std::vector<Step> steps = {step_of({0, 5}, {1, 2}, {0, 0}, {pending_steps == 0, pending_steps == 0}),
                                     step_of({1, 6}, {3, 4}, {0, 0}, {0, 0}), step_of({2, 7}, {5, 6}, {0, 1}, {0, 0}),
                                     step_of({3, 8}, {7, 8}, {0, 0}, {0, 0})};
    for (std::size_t t = 0; t < steps.size(); ++t) {
      if (t == 1) {
        Archive ar;
        saved.save(ar, "x.nstep.");
        TempDir dir("nstep");
        ar.save(dir / "w.npz");
        NStepWindows fresh(3, 0.7, 1, 1);
        fresh.load(Archive::load(dir / "w.npz"), "x.nstep.");
        EXPECT_EQ(fresh.pending(), saved.pending());
        saved = fresh;
        NStepWindows other_n(2, 0.7, 1, 1);
        EXPECT_THROW(other_n.load(Archive::load(dir / "w.npz"), "x.nstep."), LoadError);
      }
      straight.add(steps[t].batch(), 1.0, ra);
      saved.add(steps[t].batch(), 1.0, rb);
    }
    EXPECT_EQ(straight.pending(), saved.pending());
    EXPECT_GT(ra.size(), 0);
    EXPECT_EQ(contents(ra), contents(rb)) << pending_steps;
  }
}

// Seed 0 and n = 5. A probe of seeds 0-2 x n in {2, 3, 5} (2026-12-21): 17 of the 18 runs end at
// 100 % (final returns 7.2-7.9 against 6.5-7.9 one-step); SAC n = 3 seed 0 ends at 35 %.
void expect_learns_with_five_step_returns(const std::string& algo) {
  TempDir dir(algo);
  RunConfig c = small_config(algo, 3000);
  c.of<Td3Config>().n_step = c.of<SacConfig>().n_step = 5;
  const TrainResult r = train_toy(c, dir.str());
  EXPECT_GE(r.last_eval.success_rate, 0.9) << algo << ": mean return " << r.last_eval.mean_return;
}

TEST(RlNStep, Td3WithFiveStepReturnsLearnsTheToyTask) { expect_learns_with_five_step_returns("td3"); }
TEST(RlNStep, SacWithFiveStepReturnsLearnsTheToyTask) { expect_learns_with_five_step_returns("sac"); }

}  // namespace
}  // namespace docksim::agents

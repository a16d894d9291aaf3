// The RL plumbing: .npz files (read back by numpy), SHA-256, observation/reward normalisation,
// the replay buffer, GAE, the IQM and its bootstrap interval, configuration keys.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "docksim/error.h"
#include "docksim/agents/eval_stats.h"
#include "docksim/agents/npz.h"
#include "docksim/agents/obs_normalizer.h"
#include "docksim/agents/replay_buffer.h"
#include "rl_test_util.h"
#include "docksim/agents/rollout_buffer.h"
#include "docksim/agents/sha256.h"
#include "docksim/agents/sac.h"
#include "docksim/agents/td3.h"

namespace docksim::agents {
namespace {

using testing::read_text;
using testing::TempDir;

TEST(RlNpz, RoundTripAndNumpyReadsEveryDtype) {
  TempDir dir("npz");
  const std::vector<float> m = {1, 2, 3, 4, 5, 6};  // 2x3 column-major: [[1, 3, 5], [2, 4, 6]]
  const std::vector<double> d = {0.1, -2.5e300};
  const std::vector<std::int64_t> i = {-7, 1LL << 40};
  const std::string text = "{\"a\": 1}";
  write_npz(dir / "x.npz", {NpyArray::f32("m", {2, 3}, m, true), NpyArray::f64("d", {2}, d), NpyArray::i64("i", {2}, i),
                            NpyArray::u8("t", {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}),
                            NpyArray::f64("empty", {0}, {})});
  const auto back = read_npz(dir / "x.npz");
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back[0].as_f32(), m);
  EXPECT_EQ(back[0].shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(back[1].as_f64(), d);
  EXPECT_EQ(back[2].as_i64(), i);
  EXPECT_EQ(back[4].count(), 0);
  const std::string py = "import numpy as np, json; z = np.load('" + (dir / "x.npz") + "');"
      "assert (z['m'] == np.array([[1, 3, 5], [2, 4, 6]], np.float32)).all() and z['m'].dtype == np.float32;"
      "assert z['d'][1] == -2.5e300 and z['i'][1] == 2**40 and z['empty'].shape == (0,);"
      "assert json.loads(z['t'].tobytes()) == {'a': 1}";
  EXPECT_EQ(std::system(("/usr/bin/python3 -c \"" + py + "\"").c_str()), 0);
}

TEST(RlSha256, KnownVectors) {
  auto h = [](const std::string& s) { return sha256_hex({reinterpret_cast<const unsigned char*>(s.data()), s.size()}); };
  EXPECT_EQ(h(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(h("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(h("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(h(std::string(1000, 'a')), "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

TEST(RlNormalizer, MatchesTheBatchStatisticsAndClips) {
  ObsNormalizer n(2, true, 1e-8, 3.0);
  nn::Matrix a(2, 3), b(2, 2);
  a << 1, 2, 3, 10, 20, 30;
  b << 4, 5, 40, 50;
  n.update(a);
  n.update(b);
  // Everything merged: mean (3, 30), population variance (2, 200), count 5 + 1e-4 prior.
  EXPECT_NEAR(n.stats().mean[0], 3.0, 1e-4);
  EXPECT_NEAR(n.stats().var[1], 200.0, 0.05);
  EXPECT_NEAR(n.stats().count, 5.0001, 1e-12);
  nn::Matrix x(2, 1), y;
  x << 3 + std::sqrt(2.0), 1000;
  n.normalize(x, y);
  EXPECT_NEAR(y(0, 0), 1.0, 1e-3);
  EXPECT_EQ(y(1, 0), 3.0f);  // clipped
  RewardScaler r(1, true, 0.5);
  std::vector<double> rew = {2.0};
  r.scale(rew, {1});
  EXPECT_EQ(r.returns()[0], 0.0);  // reset at the episode end
}

TEST(RlReplayBuffer, WrapsAroundAndSamplesOnlyStoredTransitions) {
  ReplayBuffer rb(5, 1, 1);
  for (int k = 0; k < 8; ++k) {
    const float o = static_cast<float>(k), a = -o, n = o + 0.5f;
    rb.add({&o, 1}, {&a, 1}, k, {&n, 1}, k % 2 == 1);
  }
  EXPECT_EQ(rb.size(), 5);
  nn::Rng rng(1);
  ReplayBatch b;
  rb.sample(200, rng, b);
  for (nn::Index j = 0; j < 200; ++j) {
    EXPECT_GE(b.obs(0, j), 3.0f);  // 0..2 were overwritten
    EXPECT_EQ(b.actions(0, j), -b.obs(0, j));
    EXPECT_EQ(b.next_obs(0, j), b.obs(0, j) + 0.5f);
    EXPECT_EQ(b.rewards(j), b.obs(0, j));
    EXPECT_EQ(b.dones(j), static_cast<int>(b.obs(0, j)) % 2 == 1 ? 1.0f : 0.0f);
  }
}

TEST(RlRolloutBuffer, GaeByHand) {
  // One env, 3 steps, the episode ends at step 1: γ = 0.5, λ = 0.5.
  RolloutBuffer rb(3, 1, 1, 1);
  nn::Matrix o = nn::Matrix::Zero(1, 1), a = nn::Matrix::Zero(1, 1);
  nn::RowVector lp = nn::RowVector::Zero(1);
  const double V[3] = {1.0, 2.0, 3.0}, R[3] = {1.0, 1.0, 1.0};
  const std::uint8_t done[3] = {0, 1, 0};
  for (int t = 0; t < 3; ++t) rb.add(o, a, lp, nn::RowVector::Constant(1, static_cast<float>(V[t])), {R[t]}, {done[t]});
  rb.compute_gae(nn::RowVector::Constant(1, 4.0f), 0.5, 0.5);
  const double d2 = 1 + 0.5 * 4 - 3, d1 = 1 - 2, d0 = 1 + 0.5 * 2 - 1;
  const double A2 = d2, A1 = d1, A0 = d0 + 0.25 * A1;
  EXPECT_NEAR(rb.advantages(2), A2, 1e-6);
  EXPECT_NEAR(rb.advantages(1), A1, 1e-6);
  EXPECT_NEAR(rb.advantages(0), A0, 1e-6);
  EXPECT_NEAR(rb.returns(0), A0 + 1.0, 1e-6);
  nn::Rng rng(3);
  auto p = rb.permutation(rng);
  std::sort(p.begin(), p.end());
  EXPECT_EQ(p, (std::vector<std::int64_t>{0, 1, 2}));
}

TEST(RlEvalStats, InterquartileMeanAndBootstrap) {
  EXPECT_DOUBLE_EQ(interquartile_mean({1, 2, 3}), 2.0);                    // n < 4: the mean
  EXPECT_DOUBLE_EQ(interquartile_mean({100, 1, 2, 3, 4, 5, 6, -50}), 3.5);  // drops 2 at each end
  const std::vector<double> x = {0.9, 1.0, 0.8, 1.0, 0.7, 1.0, 0.95, NAN};
  const Interval a = iqm_bootstrap_ci(x, 2000, 7), b = iqm_bootstrap_ci(x, 2000, 7);
  EXPECT_EQ(a.n, 7);
  EXPECT_EQ(a.low, b.low);
  EXPECT_LE(a.low, a.estimate);
  EXPECT_GE(a.high, a.estimate);
  EXPECT_GE(a.low, 0.7);
  EXPECT_LE(a.high, 1.0);
  const Interval one = iqm_bootstrap_ci({0.5}, 100, 1);
  EXPECT_EQ(one.low, 0.5);
  EXPECT_EQ(one.high, 0.5);
}

TEST(RlConfig, YamlSetAndErrors) {
  TempDir dir("cfg");
  RunConfig c;
  const ConfigFields f = run_fields(c);
  std::ofstream(dir / "c.yaml") << "algo: sac\ntrain:\n  steps: 2e4\nsac:\n  hidden_sizes: [64, 32]\n  auto_entropy: false\n";
  apply_yaml_file(f, dir / "c.yaml", {"algo"});
  EXPECT_EQ(yaml_top_level(dir / "c.yaml", "algo"), "sac");
  EXPECT_EQ(c.train.steps, 20000);
  EXPECT_EQ(c.of<SacConfig>().hidden_sizes, (std::vector<std::int64_t>{64, 32}));
  EXPECT_FALSE(c.of<SacConfig>().auto_entropy);
  apply_assignment(f, "td3.learning_rate=3e-4");
  EXPECT_EQ(c.of<Td3Config>().learning_rate, 3e-4);
  try {
    apply_assignment(f, "td3.learning_rat=1");
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'td3.learning_rate'"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "bad.yaml") << "ppo:\n  n_steps: many\n";
  try {
    apply_yaml_file(f, dir / "bad.yaml");
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:12: ppo.n_steps: not a number (got 'many')"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(apply_assignment(f, "train.steps=1.5"), LoadError);
  // JSON round trip of every key.
  RunConfig d;
  config_from_json(run_fields(d), config_to_json(f), "test");
  EXPECT_EQ(config_to_json(run_fields(d)), config_to_json(f));
}

}  // namespace
}  // namespace docksim::agents

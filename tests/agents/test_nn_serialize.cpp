// Parameters to and from named tensors and flat vectors; shape mismatches say exactly what.
#include <gtest/gtest.h>

#include "docksim/agents/nn/critic.h"
#include "docksim/agents/nn/gaussian_policy.h"
#include "docksim/agents/nn/init.h"
#include "docksim/agents/nn/serialize.h"
#include "docksim/agents/nn/tanh_gaussian_policy.h"

namespace docksim::nn {
namespace {

const MlpDef kActor{12, {400, 300, 200, 100}, 3, Activation::kReLU, Activation::kTanh};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ShapeError& e) {
    return e.what();
  }
  return "(no ShapeError)";
}

TEST(NnSerialize, NamedTensorsRoundTripAnMlp) {
  Mlp a(kActor), b(kActor);
  Rng rng(1);
  init_orthogonal(a, rng);
  const auto tensors = save_tensors(a.tensors("actor."));
  ASSERT_EQ(tensors.size(), 10u);
  EXPECT_EQ(tensors[0].name, "actor.layers.0.weight");
  EXPECT_EQ(tensors[0].rows, 400);
  EXPECT_EQ(tensors[0].cols, 12);
  EXPECT_EQ(tensors[9].name, "actor.layers.4.bias");
  EXPECT_EQ(tensors[9].rows, 3);
  EXPECT_EQ(tensors[9].cols, 1);
  EXPECT_EQ(tensors[0].data[1], a.layer(0).W()(1, 0));  // column-major
  load_tensors(tensors, b.tensors("actor."));
  EXPECT_EQ(a.params(), b.params());
}

TEST(NnSerialize, FlatRoundTripAndSizeCheck) {
  Mlp a(kActor), b(kActor);
  Rng rng(2);
  init_xavier(a, rng);
  const std::vector<float> flat = to_flat(a.tensors());
  ASSERT_EQ(static_cast<Index>(flat.size()), a.num_params());
  from_flat(flat, b.tensors());
  EXPECT_EQ(a.params(), b.params());
  const std::vector<float> short_flat(flat.begin(), flat.end() - 1);
  EXPECT_EQ(message_of([&] { from_flat(short_flat, b.tensors()); }),
            "flat parameters: size mismatch (got " + std::to_string(flat.size() - 1) +
                ", expected " + std::to_string(flat.size()) + ")");
}

TEST(NnSerialize, MismatchesNameTheTensorAndTheDimension) {
  Mlp wide(MlpDef{12, {400, 300}, 3}), narrow(MlpDef{12, {400, 200}, 3});
  const auto file = save_tensors(wide.tensors("actor."));
  // layer 1 is 300x400 in the file, 200x400 in the model; layer 2 is 3x300 vs 3x200.
  try {
    load_tensors(file, narrow.tensors("actor."));
    FAIL() << "no error";
  } catch (const ShapeError& e) {
    EXPECT_STREQ(e.what(), "tensor 'actor.layers.1.weight': rows mismatch (got 300, expected 200)");
    EXPECT_EQ(e.tensor(), "actor.layers.1.weight");
    EXPECT_EQ(e.dimension(), "rows");
    EXPECT_EQ(e.got(), 300);
    EXPECT_EQ(e.expected(), 200);
  }
  Mlp other_obs(MlpDef{9, {400, 300}, 3});
  EXPECT_EQ(message_of([&] { load_tensors(file, other_obs.tensors("actor.")); }),
            "tensor 'actor.layers.0.weight': cols mismatch (got 12, expected 9)");
  Mlp deeper(MlpDef{12, {400, 300, 3}, 3});
  EXPECT_EQ(message_of([&] { load_tensors(file, deeper.tensors("actor.")); }),
            "tensor 'actor.layers.3.weight' missing (expected shape 3x3)");
  Mlp shallower(MlpDef{12, {400}, 3});
  EXPECT_EQ(message_of([&] { load_tensors(save_tensors(wide.tensors("actor.")), shallower.tensors("critic.")); }),
            "tensor 'critic.layers.0.weight' missing (expected shape 400x12)");
  auto extra = file;
  extra.push_back({"actor.log_std", 3, 1, {0.f, 0.f, 0.f}});
  EXPECT_EQ(message_of([&] { load_tensors(extra, wide.tensors("actor.")); }),
            "unexpected tensor 'actor.log_std' (shape 3x1)");
  auto dup = file;
  dup.push_back(file[0]);
  EXPECT_EQ(message_of([&] { load_tensors(dup, wide.tensors("actor.")); }),
            "tensor 'actor.layers.0.weight' appears twice");
  auto bad = file;
  bad[1].data.pop_back();
  EXPECT_EQ(message_of([&] { load_tensors(bad, wide.tensors("actor.")); }),
            "tensor 'actor.layers.0.bias': has 399 values, its shape 400x1 needs 400");
}

TEST(NnSerialize, FailedLoadLeavesTheModelUnchanged) {
  Mlp a(MlpDef{4, {8}, 2}), b(MlpDef{4, {8}, 2});
  Rng rng(3);
  init_xavier(a, rng);
  init_xavier(b, rng);
  auto file = save_tensors(a.tensors());
  file.back().rows = 3;  // the last tensor is wrong: nothing may be written
  file.back().data.push_back(0.f);
  const Vector before = b.params();
  EXPECT_THROW(load_tensors(file, b.tensors()), ShapeError);
  EXPECT_EQ(b.params(), before);
}

TEST(NnSerialize, PolicyAndCriticTensorNames) {
  DiagGaussianPolicy ppo(MlpDef{9, {64}, 3});
  auto t = ppo.tensors("pi.");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].name, "pi.mean.layers.0.weight");
  EXPECT_EQ(t[4].name, "pi.log_std");
  EXPECT_EQ(t[4].rows, 3);
  TanhGaussianPolicy sac(TanhGaussianPolicy::trunk_def(9, {64}, 3));
  EXPECT_EQ(sac.tensors("actor.")[2].name, "actor.trunk.layers.1.weight");
  EXPECT_EQ(sac.tensors("actor.")[2].rows, 6);  // [mean; log σ]
  QCritic q(9, 3, {64});
  EXPECT_EQ(q.tensors("qf1.")[0].cols, 12);      // [s; a]
  // log σ round-trips with the rest.
  ppo.log_std() << -0.5f, 0.25f, 1.0f;
  DiagGaussianPolicy copy(MlpDef{9, {64}, 3});
  load_tensors(save_tensors(ppo.tensors("pi.")), copy.tensors("pi."));
  EXPECT_EQ(copy.log_std(), ppo.log_std());
}

}  // namespace
}  // namespace docksim::nn

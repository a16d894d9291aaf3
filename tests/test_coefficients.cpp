// Scaled vehicle coefficients (a scenario's `coefficients:`, scenarios/README.md): a fixed factor
// simulates exactly the vehicle compiled with those coefficients; a range draws one factor per
// episode from its own stream of the episode seed; bad factors get one clear message.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "docksim/env.h"
#include "docksim/error.h"
#include "docksim/model.h"
#include "docksim/scenario.h"
#include "docksim/simulator.h"
#include "support/test_scenarios.h"

using namespace docksim;

namespace {

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

std::string error_of(const std::string& yaml) {
  try {
    load_scenario(test::write_temp("coef.yaml", yaml));
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

// Runs 40 control steps of changing commands from one start; returns the poses and velocities.
std::vector<double> trajectory(Simulator& sim, const CoefficientScale& scale) {
  Vec6 eta0, nu0;
  eta0 << 1.0, -2.0, 3.0, 0.05, -0.1, 0.7;
  nu0 << 0.6, 0.1, -0.05, 0.02, 0.01, -0.1;
  State s = sim.reset(eta0, nu0, 7, scale);
  std::vector<double> out;
  const std::size_t n = s.commands.size();
  for (int k = 0; k < 40; ++k) {
    std::vector<double> cmd(n);
    for (std::size_t i = 0; i < n; ++i) cmd[i] = std::sin(0.3 * k + static_cast<double>(i));
    sim.step(s, cmd);
    const Vec6 e = eta(s), v = nu(sim.model(), s);
    out.insert(out.end(), e.data(), e.data() + 6);
    out.insert(out.end(), v.data(), v.data() + 6);
  }
  return out;
}

TEST(Coefficients, AScaledEpisodeIsTheVehicleCompiledWithScaledCoefficients) {
  for (const Mode mode : {Mode::kSixDof, Mode::kPlanar}) {
    const VehicleDef v = test::deepleng();
    VehicleDef scaled = v;
    scaled.added_mass *= 1.3;
    scaled.damping.linear *= 0.7;
    scaled.damping.forward_speed *= 0.7;
    scaled.damping.quadratic *= 0.7;
    SimDef sim;
    sim.mode = mode;
    Simulator nominal(compile_model(v, {}, sim)), direct(compile_model(scaled, {}, sim));
    const std::vector<double> reference = trajectory(direct, {});
    EXPECT_EQ(trajectory(nominal, {1.3, 0.7}), reference);  // bit for bit
    // The dynamics change the motion (else this test would prove nothing) ...
    Simulator fresh(compile_model(v, {}, sim));
    const std::vector<double> unscaled = trajectory(fresh, {});
    EXPECT_GT(std::abs(unscaled[unscaled.size() - 12] - reference[reference.size() - 12]), 1e-3);
    // ... and the next nominal episode is the vehicle file's again, bit for bit.
    EXPECT_EQ(trajectory(nominal, {}), unscaled);
    EXPECT_EQ(nominal.model().hydro.M_A, compile_model(v, {}, sim)->hydro.M_A);  // the Model is untouched
  }
}

TEST(Coefficients, ARangeDrawsOneFactorPerEpisodeFromItsOwnStream) {
  const std::string plain =
      test::scenario_yaml("  actuated: [surge, lat_rear, lat_front]\n  workspace: {x: [-9, 9], y: [-9, 9]}\n");
  auto dr = std::make_shared<const ScenarioDef>(load_scenario(
      test::write_temp("coef_dr.yaml", plain + "coefficients: {added_mass: [0.8, 1.2], damping: [0.5, 1.5]}\n")));
  auto base = std::make_shared<const ScenarioDef>(load_scenario(test::write_temp("coef_plain.yaml", plain)));
  DockingEnv a(dr), b(dr), c(base);
  std::vector<double> am, dm;
  for (int k = 0; k < 50; ++k) {
    const StepResult ra = a.reset(k == 0 ? std::optional<std::uint64_t>(11) : std::nullopt);
    const StepResult rc = c.reset(k == 0 ? std::optional<std::uint64_t>(11) : std::nullopt);
    EXPECT_EQ(ra.obs, rc.obs) << "episode " << k << ": the starts are those of the scenario without coefficients";
    am.push_back(a.state().coefficients.added_mass);
    dm.push_back(a.state().coefficients.damping);
    EXPECT_EQ(c.state().coefficients.added_mass, 1.0);
  }
  EXPECT_GE(*std::min_element(am.begin(), am.end()), 0.8);
  EXPECT_LT(*std::max_element(am.begin(), am.end()), 1.2);
  EXPECT_LT(*std::min_element(am.begin(), am.end()), 0.85);  // spread over the range
  EXPECT_GT(*std::max_element(am.begin(), am.end()), 1.15);
  EXPECT_GE(*std::min_element(dm.begin(), dm.end()), 0.5);
  EXPECT_LT(*std::max_element(dm.begin(), dm.end()), 1.5);
  EXPECT_NE(am, dm);
  // The same episode seed: the same factors and the same motion.
  const std::vector<double> full(a.action_space().size(), 1.0);
  a.reset(99);
  b.reset(99);
  EXPECT_EQ(a.state().coefficients.added_mass, b.state().coefficients.added_mass);
  EXPECT_EQ(a.state().coefficients.damping, b.state().coefficients.damping);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(a.step(full).obs, b.step(full).obs);
}

TEST(Coefficients, BadFactorsNameTheKey) {
  const std::string s = test::scenario_yaml();
  EXPECT_HAS(error_of(s + "coefficients: {added_mass: 0}\n"), "coefficients.added_mass: out of range");
  EXPECT_HAS(error_of(s + "coefficients: {damping: [1.2, 0.8]}\n"), "coefficients.damping: min must be <= max");
  EXPECT_HAS(error_of(s + "coefficients: {damping: [0, 0.8]}\n"), "coefficients.damping: out of range (got [0, 0.8], expected factors > 0)");
  EXPECT_HAS(error_of(s + "coefficients: {damping: [0.8]}\n"), "coefficients.damping: expected [min, max]");
  EXPECT_HAS(error_of(s + "coefficients: {added_mas: 1.1}\n"), "coefficients.added_mas: unknown key (did you mean 'added_mass'?)");
  EXPECT_HAS(error_of(s + "coefficients: {added_mass: 11}\n"), "coefficients.added_mass: out of range");
}

}  // namespace

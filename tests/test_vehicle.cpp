#include <gtest/gtest.h>

#include "docksim/error.h"
#include "docksim/hydrodynamics.h"
#include "docksim/vehicle.h"
#include "support/test_vehicles.h"

using namespace docksim;
using docksim::test::vehicle_from_yaml;

namespace {

std::string deepleng_text_with(const std::string& from, const std::string& to) {
  std::ifstream in(test::source_path("assets/vehicles/deepleng.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  return text;
}

std::string load_error(const std::string& name, const std::string& yaml) {
  try {
    vehicle_from_yaml(name, yaml);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Vehicle, DeeplengHasEveryCoefficientOfFacts) {
  VehicleDef v = test::deepleng();
  EXPECT_EQ(v.mass, 74.0);
  EXPECT_EQ(v.inertia_G.diagonal(), Vec3(1.1368, 87.0, 87.0));
  EXPECT_EQ(v.r_BoG_B, Vec3(0, 0, 0.025));   // URDF z-up -0.025 -> SNAME z-down +0.025
  EXPECT_EQ(v.r_BoB_B, Vec3(0, 0, -0.025));
  EXPECT_EQ(v.volume, 0.074);
  EXPECT_TRUE(v.neutrally_buoyant);
  Vec6 ma;
  ma << 7.4, 184.72, 184.72, 0.07, 46.18, 46.18;
  EXPECT_EQ(Vec6(v.added_mass.diagonal()), ma);
  Vec6 dl;
  dl << 15.51, 21.48, 21.48, 10, 32, 32;
  EXPECT_EQ(Vec6(v.damping.linear.diagonal()), dl);
  EXPECT_EQ(Vec6(v.damping.forward_speed.diagonal()), dl);
  Vec6 dq;
  dq << 7.81, 779.4, 779.4, 15, 2020, 2020;
  EXPECT_EQ(Vec6(v.damping.quadratic.diagonal()), dq);
  EXPECT_EQ(v.damping.forward_speed_term, ForwardSpeedTerm::kAbsolute);
  ASSERT_EQ(v.thrusters.size(), 5u);
  const double xs[5] = {-1.49, -0.857, 0.998, -0.703, 0.815};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(v.thrusters[i].position_B.x(), xs[i]);
    EXPECT_EQ(v.thrusters[i].max_rpm, 150.0);
    EXPECT_EQ(v.thrusters[i].thrust_coefficient, 0.00262);
    EXPECT_EQ(v.thrusters[i].max_thrust, 60.0);
  }
  EXPECT_EQ(v.nose_B, Vec3(1.35, 0, 0));
}

TEST(Vehicle, RigidBodyMassAboutTheOriginByHand) {
  VehicleDef v = test::deepleng();
  Mat6 M = rigid_body_mass(v);
  EXPECT_DOUBLE_EQ(M(1, 3), -74.0 * 0.025);  // Y_pdot = -m z_g
  EXPECT_DOUBLE_EQ(M(0, 4), 74.0 * 0.025);   // X_qdot = m z_g
  EXPECT_DOUBLE_EQ(M(3, 3), 1.1368 + 74.0 * 0.025 * 0.025);
  EXPECT_DOUBLE_EQ(M(5, 5), 87.0);
  EXPECT_LT((M - M.transpose()).norm(), 1e-15);
}

TEST(Vehicle, SteadySurgeSpeedSolvesTheDampingBalance) {
  // 58.95 N = 15.51 u + (15.51 + 7.81) u^2  ->  u = 1.29179 m/s
  VehicleDef v = test::deepleng();
  const double T = 0.00262 * 150.0 * 150.0;
  const double u = steady_surge_speed(v, T);
  EXPECT_NEAR(u, 1.2918, 1e-4);
  EXPECT_NEAR(15.51 * u + 23.32 * u * u, T, 1e-9);
}

TEST(Vehicle, AllocationColumnsAreForceAndMomentOfEachThruster) {
  VehicleDef v = test::deepleng();
  auto A = thrust_allocation(v);
  ASSERT_EQ(A.cols(), 5);
  EXPECT_EQ(A.col(0).head<3>(), Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(A(5, 1), -0.857);  // rear lateral: yaw moment x*F_y
  EXPECT_DOUBLE_EQ(A(5, 2), 0.998);
  EXPECT_DOUBLE_EQ(A(4, 3), 0.703);   // rear vertical: pitch moment -x*F_z
  EXPECT_DOUBLE_EQ(A(4, 4), -0.815);
}

TEST(Vehicle, UuvConventionReadsNegativeDampingAndZUpFrame) {
  const std::string uuv = R"(
convention: uuv
mass: 74
inertia: {ixx: 1.1368, iyy: 87, izz: 87, ixy: 0.5}
center_of_gravity: [0, 0, -0.025]
center_of_buoyancy: [0, 0, 0.025]
volume: 0.074
neutrally_buoyant: true
added_mass: [7.4, 184.72, 184.72, 0.07, 46.18, 46.18]
linear_damping: [-15.51, -21.48, -21.48, -10, -32, -32]
forward_speed_damping: [-15.51, -21.48, -21.48, -10, -32, -32]
quadratic_damping: [-7.81, -779.4, -779.4, -15, -2020, -2020]
hull: {length: 3.0, diameter: 0.28}
thrusters:
  - {name: surge, position: [-1.49, 0, 0], direction: [1, 0, 0], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60}
  - {name: lat, position: [0.998, 0, 0.1], direction: [0, 1, 0], max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60}
)";
  std::vector<std::string> warnings;
  VehicleDef v = load_vehicle(test::write_temp("uuv.yaml", uuv), &warnings);
  EXPECT_EQ(v.r_BoG_B, Vec3(0, 0, 0.025));
  EXPECT_EQ(v.damping.linear(0, 0), 15.51);
  EXPECT_EQ(v.damping.quadratic(5, 5), 2020.0);
  EXPECT_EQ(v.damping.forward_speed_term, ForwardSpeedTerm::kSigned);  // UUV semantics kept
  EXPECT_EQ(v.inertia_G(0, 1), -0.5);                                   // T I T, T = diag(1,-1,-1)
  EXPECT_EQ(v.thrusters[1].direction_B, Vec3(0, -1, 0));                // port in FLU = -y in SNAME
  EXPECT_EQ(v.thrusters[1].position_B, Vec3(0.998, 0, -0.1));
  // facts.md: with the signed term DeepLeng's reverse damping peaks near 7.8 N at u = -1 m/s,
  // far below the 58.95 N of full reverse thrust. Both findings are warned about.
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("the damping turns negative within 1.5x the top speed 1.29 m/s in: sway (below u = -1.0"),
            std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("never balances full reverse thrust (58.95 N; the largest reverse damping force is 7.81 N"),
            std::string::npos) << warnings[1];
  // The shipped file uses |u| and is silent.
  std::vector<std::string> none;
  load_vehicle(test::source_path("assets/vehicles/deepleng.yaml"), &none);
  EXPECT_TRUE(none.empty());
}

TEST(Vehicle, BadFilesGiveOneClearMessage) {
  std::string e = load_error("a.yaml", deepleng_text_with("mass: 74.0", "mas: 74.0"));
  EXPECT_NE(e.find("a.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("mas: unknown key (did you mean 'mass'?)"), std::string::npos) << e;
  e = load_error("typo.yaml", deepleng_text_with("mass: 74.0", "mass: 74.0\nvolme: 1"));
  EXPECT_NE(e.find("typo.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("volme: unknown key (did you mean 'volume'?)"), std::string::npos) << e;
  e = load_error("neg.yaml", deepleng_text_with("mass: 74.0", "mass: -1"));
  EXPECT_NE(e.find("mass: out of range (got -1, expected a value in (0, inf])"), std::string::npos) << e;
  e = load_error("type.yaml", deepleng_text_with("mass: 74.0", "mass: heavy"));
  EXPECT_NE(e.find("mass: expected a number (got 'heavy')"), std::string::npos) << e;
  e = load_error("sign.yaml", deepleng_text_with("linear_damping: [15.51", "linear_damping: [-15.51"));
  EXPECT_NE(e.find("add `convention: uuv`"), std::string::npos) << e;
  e = load_error("am.yaml", deepleng_text_with("added_mass: [7.4, 184.72", "added_mass: [7.4, 184.72, 1"));
  EXPECT_NE(e.find("added_mass: expected 6 (diagonal) or 36 numbers, or 6 rows of 6 (got 7 numbers)"), std::string::npos) << e;
  e = load_error("thr.yaml", deepleng_text_with("max_rpm: 150, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}\n  - {name: lat_rear",
                                               "max_rpm: 0, thrust_coefficient: 0.00262, max_thrust: 60, dynamics: {type: zero_order}}\n  - {name: lat_rear"));
  EXPECT_NE(e.find("thrusters[0].max_rpm: out of range (got 0"), std::string::npos) << e;
  e = load_error("dyn.yaml", deepleng_text_with("dynamics: {type: zero_order}", "dynamics: {type: second_order}"));
  EXPECT_NE(e.find("thrusters[0].dynamics.type: unknown rotor dynamics (got 'second_order'"), std::string::npos) << e;
  e = load_error("missing.yaml", deepleng_text_with("volume: 0.074", ""));
  EXPECT_NE(e.find("volume: required key is missing"), std::string::npos) << e;
  try {
    load_vehicle("/nonexistent/v.yaml");
    FAIL();
  } catch (const LoadError& err) {
    EXPECT_STREQ(err.what(), "/nonexistent/v.yaml: cannot open file (missing or unreadable)");
  }
  e = load_error("syntax.yaml", "mass: [1, 2\n");
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(Vehicle, ErrorNamesLineAndColumn) {
  std::string text = deepleng_text_with("mass: 74.0", "mass: -3");
  auto path = test::write_temp("line.yaml", text);
  int line = 1;
  for (std::size_t i = 0; i < text.find("mass: -3"); ++i) line += text[i] == '\n';
  try {
    load_vehicle(path);
    FAIL();
  } catch (const LoadError& err) {
    EXPECT_EQ(err.where().line, line);
    EXPECT_EQ(err.where().col, 7);  // the value, after "mass: "
    EXPECT_EQ(err.key_path(), "mass");
  }
}

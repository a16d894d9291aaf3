// docksim tests — the Bullet path against an independent RK4 integrator of Fossen's equations.
//
// DESIGN.md, "Added mass on top of Bullet": the engine applies, every Bullet substep, the force
// that makes Bullet's integrator reproduce Fossen's equations. This file proves it in free
// motion: the engine's Simulator (leapfrog, physics step 0.01 s) and tests/support's
// ReferenceFossen (classical RK4, 1 ms, written from the equations and sharing nothing with the
// engine but the VehicleDef data) are driven by the same command sequences for 60 s with 0.5 s
// control steps, and must agree at every control step to
//   |p_engine - p_reference| <= 1 cm   and   |psi_engine - psi_reference| <= 0.5 deg
// (6 DOF also: the full attitude difference angle <= 0.5 deg).
//
// Part 1 checks the reference on its own against exact answers (steady surge speed, energy
// and momentum conservation in free tumbling, drifting with the current, rotor dynamics,
// Fossen's closed-form restoring vector, step convergence) and the shipped vehicle file against
// facts.md. Part 2 is the agreement suite, one named test per maneuver x mode x current; each
// prints its maximum errors ("[agreement] ...") and records them as test properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "docksim/model.h"
#include "docksim/simulator.h"
#include "docksim/state.h"
#include "docksim/vehicle.h"
#include "reference_fossen.h"

namespace {

using docksim::reference::RefOptions;
using docksim::reference::ReferenceFossen;
using docksim::reference::RefState;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

std::string deepleng_path() {
  return std::string(DOCKSIM_SOURCE_DIR) + "/assets/vehicles/deepleng.yaml";
}

Vec6 diag6(double a, double b, double c, double d, double e, double f) {
  Vec6 v;
  v << a, b, c, d, e, f;
  return v;
}

// DeepLeng typed in from shared/paper/facts.md (URDF z-up CG/CB converted to SNAME z-down),
// so that the reference's self-checks do not depend on the YAML loader.
docksim::VehicleDef deepleng_by_hand() {
  docksim::VehicleDef v;
  v.name = "deepleng_by_hand";
  v.mass = 74.0;
  v.inertia_G = Eigen::Vector3d(1.1368, 87.0, 87.0).asDiagonal();
  v.r_BoG_B = {0.0, 0.0, 0.025};
  v.r_BoB_B = {0.0, 0.0, -0.025};
  v.volume = 0.074;
  v.neutrally_buoyant = true;
  v.added_mass = diag6(7.4, 184.72, 184.72, 0.07, 46.18, 46.18).asDiagonal();
  v.damping.linear = diag6(15.51, 21.48, 21.48, 10.0, 32.0, 32.0).asDiagonal();
  v.damping.forward_speed = v.damping.linear;
  v.damping.forward_speed_term = docksim::ForwardSpeedTerm::kAbsolute;
  v.damping.quadratic = diag6(7.81, 779.4, 779.4, 15.0, 2020.0, 2020.0).asDiagonal();
  const struct { const char* name; double x; Eigen::Vector3d d; } th[] = {
      {"surge", -1.49, Eigen::Vector3d::UnitX()},
      {"lat_rear", -0.857, Eigen::Vector3d::UnitY()},
      {"lat_front", 0.998, Eigen::Vector3d::UnitY()},
      {"vert_rear", -0.703, Eigen::Vector3d::UnitZ()},
      {"vert_front", 0.815, Eigen::Vector3d::UnitZ()},
  };
  for (const auto& t : th) {
    docksim::ThrusterDef d;
    d.name = t.name;
    d.position_B = {t.x, 0.0, 0.0};
    d.direction_B = t.d;
    d.max_rpm = 150.0;
    d.thrust_coefficient = 0.00262;
    d.max_thrust = 60.0;
    v.thrusters.push_back(d);
  }
  return v;
}

// Root of (D_l + D_u + D_q) u^2 ... for diagonal surge damping with |u|: T = a u + b u^2.
double steady_surge_by_hand(double a, double b, double T) {
  return (-a + std::sqrt(a * a + 4.0 * b * T)) / (2.0 * b);
}

// ============================================================================================
// Part 1: the reference on its own
// ============================================================================================

TEST(ReferenceFossen, EulerRoundTrip) {
  const double angles[][3] = {{0.1, -0.2, 0.3}, {-2.5, 1.2, -3.0}, {3.0, -1.4, 2.9}, {0, 0, kPi}};
  for (const auto& a : angles) {
    const Eigen::Vector3d e =
        docksim::reference::euler_zyx(docksim::reference::quat_from_euler_zyx(a[0], a[1], a[2]));
    EXPECT_NEAR(docksim::reference::wrap_pi(e(0) - a[0]), 0.0, 1e-12);
    EXPECT_NEAR(docksim::reference::wrap_pi(e(1) - a[1]), 0.0, 1e-12);
    EXPECT_NEAR(docksim::reference::wrap_pi(e(2) - a[2]), 0.0, 1e-12);
  }
  // R = Rz(psi) Ry(theta) Rx(phi), compared with Eigen's AngleAxis product.
  const Eigen::Quaterniond q = docksim::reference::quat_from_euler_zyx(0.3, -0.4, 1.1);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  EXPECT_LT((q.toRotationMatrix() - R).norm(), 1e-12);
  EXPECT_NEAR(docksim::reference::wrap_pi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(docksim::reference::wrap_pi(-kPi), kPi, 1e-12);
}

// Full surge thrust: k n^2 = 0.00262 * 150^2 = 58.95 N, balanced by
// (15.51 + 15.51 |u| + 7.81 |u|) u  ->  u = 1.2918 m/s (planar: exactly).
//
// In 6 DOF the straight run is not stable: the Munk moment (Z_wdot - X_udot) u w = 229 w [N m]
// outweighs the small metacentric restoring BG W = 0.05 m x 726 N. Linearised about u0 = 1.29
// (heave, pitch rate, pitch):
//   (m + Z_wdot) w_dot = (m + X_udot) u0 q - (D_l + u0 D_u)_w w
//   I_yy,total   q_dot = (Z_wdot - X_udot) u0 w - (D_l + u0 D_u)_q q - BG W theta
// gives s^3 + 0.74 s^2 - 0.32 s + 0.052 (a negative coefficient: unstable), and the CG offset's
// surge-pitch coupling (m z_g) kicks it off, so the vehicle settles into a porpoising limit
// cycle of about +-16 deg pitch with the surge speed within about 1% of 1.2918 m/s.
TEST(ReferenceFossen, SteadySurgeSpeedDeepLengByHand) {
  const docksim::VehicleDef v = deepleng_by_hand();
  const double u_exact = steady_surge_by_hand(15.51, 15.51 + 7.81, 0.00262 * 150.0 * 150.0);
  EXPECT_NEAR(u_exact, 1.2918, 5e-5);
  for (bool planar : {true, false}) {
    RefOptions opt;
    opt.planar = planar;
    ReferenceFossen ref(v, opt);
    RefState s = ref.initial_state(Vec6::Zero(), Vec6::Zero());
    const std::vector<double> cmd = {1, 0, 0, 0, 0};
    double u_min = 1e9, u_max = -1e9, theta_max = 0.0;
    for (int k = 0; k < 120; ++k) {
      ref.advance(s, cmd, 0.5);
      if (s.t > 30.0) {
        u_min = std::min(u_min, s.nu(0));
        u_max = std::max(u_max, s.nu(0));
        theta_max = std::max(theta_max, std::abs(ReferenceFossen::eta(s)(4)));
      }
    }
    EXPECT_NEAR(s.t, 60.0, 1e-12);
    if (planar) {
      EXPECT_NEAR(s.nu(0), u_exact, 1e-9);
      EXPECT_NEAR(s.nu(1), 0.0, 1e-12);
      EXPECT_NEAR(s.nu(5), 0.0, 1e-12);
      EXPECT_EQ(s.p_W(2), 0.0);
    } else {
      // Porpoising: bounded, slightly slower than the straight run.
      EXPECT_LT(u_max, u_exact + 3e-3);
      EXPECT_GT(u_min, 0.985 * u_exact);
      EXPECT_GT(theta_max, 5.0 * kDeg);
      EXPECT_LT(theta_max, 25.0 * kDeg);
      EXPECT_NEAR(s.nu(1), 0.0, 1e-12);   // no sway or yaw appears
      EXPECT_NEAR(s.nu(5), 0.0, 1e-12);
    }
  }
}

// Free tumbling with no damping, no thrust, neutral buoyancy and r_b = r_g: no external
// force or moment, so the kinetic energy 0.5 nu^T M nu and the world-frame impulses
//   P_W = R p,   H_W = R L + p_W x R p   ([p; L] = M nu)
// are constant (Kirchhoff). A full symmetric M_A exercises every coupling.
TEST(ReferenceFossen, FreeTumblingConservesEnergyAndMomentum) {
  docksim::VehicleDef v = deepleng_by_hand();
  v.damping = docksim::DampingDef{};
  v.r_BoG_B = {0.01, -0.02, 0.025};
  v.r_BoB_B = v.r_BoG_B;
  Mat6 A = v.added_mass;
  A(0, 4) = A(4, 0) = 1.5;
  A(1, 5) = A(5, 1) = -3.0;
  A(2, 3) = A(3, 2) = 0.4;
  A(0, 1) = A(1, 0) = 2.0;
  v.added_mass = A;
  for (bool with_spin_only : {false, true}) {
    RefOptions opt;
    ReferenceFossen ref(v, opt);
    const Vec6 nu0 = with_spin_only ? diag6(0, 0, 0, 2.0, 0.3, -0.2)
                                    : diag6(0.5, 0.1, -0.2, 1.0, 0.3, -0.2);
    RefState s = ref.initial_state(diag6(1, 2, 3, 0.2, -0.1, 0.5), nu0);
    auto impulses = [&](const RefState& st, Eigen::Vector3d& P, Eigen::Vector3d& H) {
      const Vec6 h = ref.mass_total() * st.nu;
      const Eigen::Matrix3d R = st.q_WB.toRotationMatrix();
      P = R * h.head<3>();
      H = R * h.tail<3>() + st.p_W.cross(P);
    };
    Eigen::Vector3d P0, H0, P, H;
    impulses(s, P0, H0);
    const double E0 = ref.kinetic_energy(s.nu);
    const std::vector<double> cmd(5, 0.0);
    double max_rel = 0.0;
    for (int k = 0; k < 20; ++k) {
      ref.advance(s, cmd, 0.5);
      max_rel = std::max(max_rel, std::abs(ref.kinetic_energy(s.nu) - E0) / E0);
    }
    impulses(s, P, H);
    std::printf("[ref] free tumbling (spin only=%d): max |dE|/E = %.3g, |dP| = %.3g, |dH| = %.3g\n",
                with_spin_only, max_rel, (P - P0).norm(), (H - H0).norm());
    EXPECT_LT(max_rel, 1e-9);
    EXPECT_LT((P - P0).norm(), 1e-9 * (1.0 + P0.norm()));
    EXPECT_LT((H - H0).norm(), 1e-9 * (1.0 + H0.norm()));
    // It did tumble: the attitude moved far from the start.
    EXPECT_GT(s.q_WB.angularDistance(docksim::reference::quat_from_euler_zyx(0.2, -0.1, 0.5)),
              0.5);
  }
}

// Moving with a constant current, with no thrust and neutral buoyancy, the vehicle feels no
// drag: nu_r = 0, so nu stays nu_c and the position drifts with the current.
TEST(ReferenceFossen, DriftsWithTheCurrent) {
  const docksim::VehicleDef v = deepleng_by_hand();
  RefOptions opt;
  opt.current_W = {0.2, -0.1, 0.05};
  ReferenceFossen ref(v, opt);
  const Eigen::Quaterniond q0 = docksim::reference::quat_from_euler_zyx(0.0, 0.0, 0.7);
  Vec6 nu0 = Vec6::Zero();
  nu0.head<3>() = q0.toRotationMatrix().transpose() * opt.current_W;
  RefState s = ref.initial_state(diag6(0, 0, 0, 0, 0, 0.7), nu0);
  const std::vector<double> cmd(5, 0.0);
  for (int k = 0; k < 40; ++k) ref.advance(s, cmd, 0.5);
  EXPECT_LT((s.p_W - 20.0 * opt.current_W).norm(), 1e-12);
  EXPECT_LT((s.nu - nu0).norm(), 1e-12);
}

// First-order rotor: n(t) = n_cmd (1 - exp(-t / tau)) exactly; Yoerger reaches its fixed point
// n* = sqrt(alpha n_cmd / beta).
TEST(ReferenceFossen, RotorDynamics) {
  docksim::VehicleDef v = deepleng_by_hand();
  v.thrusters[0].dynamics.type = docksim::RotorDynamicsType::kFirstOrder;
  v.thrusters[0].dynamics.time_constant = 0.4;
  v.thrusters[1].dynamics.type = docksim::RotorDynamicsType::kYoerger;
  v.thrusters[1].dynamics.alpha = 2.0;
  v.thrusters[1].dynamics.beta = 0.01;
  ReferenceFossen ref(v, RefOptions{});
  RefState s = ref.initial_state(Vec6::Zero(), Vec6::Zero());
  const std::vector<double> cmd = {0.8, 0.5, 0, 0, 0};
  for (int k = 1; k <= 10; ++k) {
    ref.advance(s, cmd, 0.25);
    EXPECT_NEAR(s.rpm[0], 120.0 * (1.0 - std::exp(-0.25 * k / 0.4)), 1e-9);
  }
  for (int k = 0; k < 20; ++k) ref.advance(s, cmd, 0.5);
  EXPECT_NEAR(s.rpm[1], std::sqrt(2.0 * 75.0 / 0.01), 1e-6);
  EXPECT_NEAR(ref.thrust(0, 200.0), 60.0, 0.0);   // clamp
  EXPECT_NEAR(ref.thrust(0, -100.0), -26.2, 1e-12);
}

// The rotated-gravity restoring force equals minus Fossen's closed form g(eta) (eq. 4.6),
// which sits on the left-hand side.
TEST(ReferenceFossen, RestoringMatchesFossenClosedForm) {
  docksim::VehicleDef v = deepleng_by_hand();
  v.neutrally_buoyant = false;           // B = rho g V = 746 N, W = 726 N: not neutral
  v.damping = docksim::DampingDef{};
  v.r_BoG_B = {0.02, -0.01, 0.025};
  v.r_BoB_B = {-0.01, 0.015, -0.03};
  ReferenceFossen ref(v, RefOptions{});
  const double W = ref.weight(), B = ref.buoyancy();
  EXPECT_NEAR(W, 74.0 * 9.81, 1e-12);
  EXPECT_NEAR(B, 1028.0 * 9.81 * 0.074, 1e-9);
  const double xg = 0.02, yg = -0.01, zg = 0.025, xb = -0.01, yb = 0.015, zb = -0.03;
  const std::vector<double> rpm(5, 0.0);
  for (const auto& a : {Eigen::Vector3d(0.3, -0.5, 1.0), Eigen::Vector3d(-1.2, 0.9, -2.0)}) {
    const double ph = a(0), th = a(1);
    Vec6 g;
    g << (W - B) * std::sin(th),
        -(W - B) * std::cos(th) * std::sin(ph),
        -(W - B) * std::cos(th) * std::cos(ph),
        -(yg * W - yb * B) * std::cos(th) * std::cos(ph) + (zg * W - zb * B) * std::cos(th) * std::sin(ph),
        (zg * W - zb * B) * std::sin(th) + (xg * W - xb * B) * std::cos(th) * std::cos(ph),
        -(xg * W - xb * B) * std::cos(th) * std::sin(ph) - (yg * W - yb * B) * std::sin(th);
    const Vec6 tau =
        ref.generalised_force(docksim::reference::quat_from_euler_zyx(ph, th, a(2)), Vec6::Zero(), rpm);
    EXPECT_LT((tau + g).norm(), 1e-9) << tau.transpose() << " vs " << -g.transpose();
  }
}

// Steady surge on the shipped vehicle file (checks the file's numbers through the reference).
TEST(ReferenceFossen, SteadySurgeSpeedDeepLengYaml) {
  const docksim::VehicleDef v = docksim::load_vehicle(deepleng_path());
  RefOptions opt;
  opt.planar = true;
  ReferenceFossen ref(v, opt);
  RefState s = ref.initial_state(Vec6::Zero(), Vec6::Zero());
  const std::vector<double> cmd = {1, 0, 0, 0, 0};
  for (int k = 0; k < 120; ++k) ref.advance(s, cmd, 0.5);
  EXPECT_NEAR(s.nu(0), 1.2918, 5e-5);
  EXPECT_NEAR(s.nu(0), steady_surge_by_hand(15.51, 15.51 + 7.81, 58.95), 1e-9);
}

// The shipped vehicle file says what facts.md says (both integrators read it, so a loader or
// data error would be invisible to the agreement tests below).
TEST(ReferenceFossen, YamlVehicleMatchesFacts) {
  const docksim::VehicleDef y = docksim::load_vehicle(deepleng_path());
  const docksim::VehicleDef f = deepleng_by_hand();
  EXPECT_DOUBLE_EQ(y.mass, f.mass);
  EXPECT_LT((y.inertia_G - f.inertia_G).norm(), 1e-12);
  EXPECT_LT((y.r_BoG_B - f.r_BoG_B).norm(), 1e-12);
  EXPECT_LT((y.r_BoB_B - f.r_BoB_B).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(y.volume, f.volume);
  EXPECT_EQ(y.neutrally_buoyant, f.neutrally_buoyant);
  EXPECT_LT((y.added_mass - f.added_mass).norm(), 1e-12);
  EXPECT_LT((y.damping.linear - f.damping.linear).norm(), 1e-12);
  EXPECT_LT((y.damping.forward_speed - f.damping.forward_speed).norm(), 1e-12);
  EXPECT_EQ(y.damping.forward_speed_term, f.damping.forward_speed_term);
  EXPECT_LT((y.damping.quadratic - f.damping.quadratic).norm(), 1e-12);
  ASSERT_EQ(y.thrusters.size(), f.thrusters.size());
  for (std::size_t i = 0; i < f.thrusters.size(); ++i) {
    SCOPED_TRACE(f.thrusters[i].name);
    EXPECT_LT((y.thrusters[i].position_B - f.thrusters[i].position_B).norm(), 1e-12);
    EXPECT_LT((y.thrusters[i].direction_B - f.thrusters[i].direction_B).norm(), 1e-12);
    EXPECT_DOUBLE_EQ(y.thrusters[i].max_rpm, f.thrusters[i].max_rpm);
    EXPECT_DOUBLE_EQ(y.thrusters[i].thrust_coefficient, f.thrusters[i].thrust_coefficient);
    EXPECT_DOUBLE_EQ(y.thrusters[i].max_thrust, f.thrusters[i].max_thrust);
    EXPECT_EQ(y.thrusters[i].dynamics.type, docksim::RotorDynamicsType::kZeroOrder);
  }
}

// The reference is converged at its 1 ms step: halving it moves a 60 s, 6-DOF random maneuver
// by far less than the agreement tolerance (RK4: the difference is ~15x the 1 ms error).
TEST(ReferenceFossen, ConvergedAtItsStep) {
  const docksim::VehicleDef v = deepleng_by_hand();
  RefState s[2];
  std::vector<ReferenceFossen> refs;
  for (double dt : {1e-3, 2e-3}) {
    RefOptions opt;
    opt.dt = dt;
    opt.current_W = {0.2, 0.1, 0.05};
    refs.emplace_back(v, opt);
  }
  for (int i = 0; i < 2; ++i) s[i] = refs[i].initial_state(diag6(0, 0, 5, 0.05, 0, 0.4), Vec6::Zero());
  std::mt19937 rng(7u);
  double max_dp = 0.0;
  for (int k = 0; k < 120; ++k) {
    std::vector<double> cmd(5);
    for (double& c : cmd) c = static_cast<double>(rng()) / 4294967295.0 * 2.0 - 1.0;
    for (int i = 0; i < 2; ++i) refs[i].advance(s[i], cmd, 0.5);
    max_dp = std::max(max_dp, (s[0].p_W - s[1].p_W).norm());
  }
  std::printf("[ref] RK4 1 ms vs 2 ms over 60 s: max |dp| = %.3g m\n", max_dp);
  EXPECT_LT(max_dp, 1e-6);
}

// ============================================================================================
// Part 2: engine (Bullet, leapfrog) against the reference
// ============================================================================================

constexpr double kDuration = 60.0;      // [s]
constexpr double kControlStep = 0.5;    // [s]
constexpr double kPhysicsStep = 0.01;   // [s]
constexpr double kPositionTol = 0.01;   // [m]
constexpr double kHeadingTol = 0.5 * kDeg;  // [rad]
constexpr int kSteps = static_cast<int>(kDuration / kControlStep);  // 120 control steps

using CommandFn = std::function<std::vector<double>(int step)>;

enum class CurrentCase { kNone, kNorth, kDiagonal };

struct Maneuver {
  std::string name;   // gtest name
  docksim::Mode mode;
  CurrentCase current;
  CommandFn commands;
};

Eigen::Vector3d current_velocity(CurrentCase c, docksim::Mode mode) {
  switch (c) {
    case CurrentCase::kNone: return Eigen::Vector3d::Zero();
    case CurrentCase::kNorth: return {0.3, 0.0, 0.0};
    case CurrentCase::kDiagonal:
      // Planar: horizontal diagonal (the planar sub-model has no heave). 6 DOF: also downwards.
      return mode == docksim::Mode::kPlanar ? Eigen::Vector3d(1, 1, 0).normalized() * 0.3
                                            : Eigen::Vector3d(1, 1, 1).normalized() * 0.3;
  }
  return Eigen::Vector3d::Zero();
}

// Deterministic uniform [-1, 1] from std::mt19937 (whose output sequence is standardised).
double uniform_pm1(std::mt19937& rng) {
  return static_cast<double>(rng()) / 4294967295.0 * 2.0 - 1.0;
}

std::vector<std::pair<std::string, CommandFn>> maneuvers(docksim::Mode mode) {
  using V = std::vector<double>;
  std::vector<std::pair<std::string, CommandFn>> m = {
      {"SurgeStep", [](int) { return V{1, 0, 0, 0, 0}; }},
      {"TurnPort", [](int) { return V{1, 1, -1, 0, 0}; }},
      {"TurnStarboardHalf", [](int) { return V{0.7, -0.5, 0.5, 0, 0}; }},
      {"PureSway", [](int) { return V{0, 1, 1, 0, 0}; }},
      // 15 s full forward, 15 s full reverse, twice.
      {"Reversals", [](int k) { return V{(k / 30) % 2 == 0 ? 1.0 : -1.0, 0, 0, 0, 0}; }},
      // Surge and turn, then reverse with the opposite turn, switching every 10 s.
      {"TurnReversals",
       [](int k) {
         const double s = (k / 20) % 2 == 0 ? 1.0 : -1.0;
         return V{s, 0.6 * s, -0.6 * s, 0, 0};
       }},
      {"Random",
       [](int k) {
         // The whole sequence from one seeded generator; step k returns row k.
         static const std::vector<V> seq = [] {
           std::mt19937 rng(20240611u);
           std::vector<V> rows(kSteps);
           for (auto& r : rows) {
             r.resize(5);
             for (double& c : r) c = uniform_pm1(rng);
           }
           return rows;
         }();
         return seq[static_cast<std::size_t>(k)];
       }},
  };
  if (mode == docksim::Mode::kSixDof) {
    m.push_back({"Heave", [](int) { return V{0, 0, 0, 1, 1}; }});
    // Opposite vertical thrusters: pitching moment 14.7 N x 1.518 m = 22 N m against a
    // restoring BG W = 0.05 m x 726 N = 36 N m, so it settles near 38 deg of pitch.
    m.push_back({"Pitch", [](int) { return V{0, 0, 0, 0.5, -0.5}; }});
    // Surge with dive and pitch, reversing the vertical thrusters every 5 s.
    m.push_back({"SurgeDivePitch", [](int k) {
                   const double s = (k / 10) % 2 == 0 ? 1.0 : -1.0;
                   return V{1, 0, 0, 0.8 * s, 0.3 * s};
                 }});
    // Everything at once: turn while heaving and pitching.
    m.push_back({"TurnHeavePitch", [](int) { return V{0.8, 0.7, -0.7, 0.6, -0.2}; }});
  }
  return m;
}

std::vector<Maneuver> all_maneuvers() {
  std::vector<Maneuver> out;
  for (docksim::Mode mode : {docksim::Mode::kPlanar, docksim::Mode::kSixDof}) {
    for (const auto& [name, fn] : maneuvers(mode)) {
      for (CurrentCase c : {CurrentCase::kNone, CurrentCase::kNorth, CurrentCase::kDiagonal}) {
        const char* m = mode == docksim::Mode::kPlanar ? "Planar" : "SixDof";
        const char* cs = c == CurrentCase::kNone    ? "NoCurrent"
                         : c == CurrentCase::kNorth ? "CurrentNorth"
                                                    : "CurrentDiagonal";
        out.push_back({std::string(m) + "_" + name + "_" + cs, mode, c, fn});
      }
    }
  }
  return out;
}

class ReferenceAgreement : public ::testing::TestWithParam<Maneuver> {};

TEST_P(ReferenceAgreement, BulletPathMatchesRk4Reference) {
  const Maneuver& man = GetParam();
  const docksim::VehicleDef vehicle = docksim::load_vehicle(deepleng_path());
  ASSERT_EQ(vehicle.thrusters.size(), 5u);
  ASSERT_EQ(vehicle.thrusters[3].name, "vert_rear");
  ASSERT_EQ(vehicle.thrusters[4].name, "vert_front");
  const Eigen::Vector3d v_c = current_velocity(man.current, man.mode);

  // Engine.
  docksim::CurrentDef cur;
  cur.type = man.current == CurrentCase::kNone ? docksim::CurrentType::kNone
                                               : docksim::CurrentType::kConstant;
  cur.velocity_W = v_c;
  docksim::SimDef sim;
  sim.mode = man.mode;
  sim.physics_step = kPhysicsStep;
  sim.control_step = kControlStep;
  auto model = docksim::compile_model(vehicle, cur, sim);
  docksim::Simulator simulator(model);

  // Reference, with the same water and gravity.
  RefOptions opt;
  opt.planar = man.mode == docksim::Mode::kPlanar;
  opt.current_W = v_c;
  opt.dt = 1e-3;
  opt.rho = sim.water_density;
  opt.g = sim.gravity;
  ReferenceFossen ref(vehicle, opt);

  // Start at rest at depth, heading 0.4 rad off north, slightly rolled and pitched (planar mode
  // zeroes roll and pitch in both). The small roll matters: DeepLeng's straight run is unstable
  // in yaw (the sway-yaw Munk moment, no fins) and in pitch, so a perfectly symmetric start
  // would leave the heading to amplified round-off (growing ~0.46/s) instead of to physics.
  const Vec6 eta0 = diag6(1.0, -2.0, 10.0, 0.05, -0.03, 0.4);
  docksim::State s = simulator.reset(eta0, Vec6::Zero(), 1);
  RefState r = ref.initial_state(eta0, Vec6::Zero());

  double max_pos = 0.0, max_head = 0.0, max_att = 0.0, max_lin = 0.0, max_ang = 0.0;
  double t_pos = 0.0, t_head = 0.0;
  double path = 0.0;
  Eigen::Vector3d last = r.p_W;
  for (int k = 0; k < kSteps; ++k) {
    const std::vector<double> cmd = man.commands(k);
    simulator.step(s, cmd);
    ref.advance(r, cmd, kControlStep);
    ASSERT_EQ(s.status, docksim::SimStatus::kOk) << s.warning;
    ASSERT_NEAR(s.t, r.t, 1e-9);

    const Vec6 e = docksim::eta(s);
    const Vec6 n = docksim::nu(simulator.model(), s);
    const Vec6 er = ReferenceFossen::eta(r);
    const double dp = (e.head<3>() - r.p_W).norm();
    const double dpsi = std::abs(docksim::reference::wrap_pi(e(5) - er(5)));
    const double datt = docksim::reference::quat_from_euler_zyx(e(3), e(4), e(5))
                            .angularDistance(r.q_WB);
    if (dp > max_pos) { max_pos = dp; t_pos = r.t; }
    if (dpsi > max_head) { max_head = dpsi; t_head = r.t; }
    max_att = std::max(max_att, datt);
    max_lin = std::max(max_lin, (n.head<3>() - r.nu.head<3>()).norm());
    max_ang = std::max(max_ang, (n.tail<3>() - r.nu.tail<3>()).norm());
    path += (r.p_W - last).norm();
    last = r.p_W;

    EXPECT_LE(dp, kPositionTol) << "t = " << r.t << " engine p = " << e.head<3>().transpose()
                                << " reference p = " << r.p_W.transpose();
    EXPECT_LE(dpsi, kHeadingTol) << "t = " << r.t << " engine psi = " << e(5)
                                 << " reference psi = " << er(5);
    if (man.mode == docksim::Mode::kSixDof) {
      EXPECT_LE(datt, kHeadingTol) << "t = " << r.t << " attitude difference " << datt / kDeg
                                   << " deg; engine eta = " << e.transpose()
                                   << " reference eta = " << er.transpose();
    } else {
      EXPECT_NEAR(e(2), eta0(2), 1e-9);
      EXPECT_NEAR(e(3), 0.0, 1e-9);
      EXPECT_NEAR(e(4), 0.0, 1e-9);
    }
    if (HasFailure()) break;  // one failing step is enough to read
  }
  const Vec6 er = ReferenceFossen::eta(r);
  std::printf("[agreement] %-40s max|dp| = %.3e m (t=%.1f)  max|dpsi| = %.3e deg (t=%.1f)  "
              "max att = %.3e deg  max|dv| = %.2e m/s  max|dw| = %.2e rad/s  path %.1f m  "
              "final eta_ref = [%.2f %.2f %.2f %.1f %.1f %.1f deg]\n",
              man.name.c_str(), max_pos, t_pos, max_head / kDeg, t_head, max_att / kDeg, max_lin,
              max_ang, path, er(0), er(1), er(2), er(3) / kDeg, er(4) / kDeg, er(5) / kDeg);
  RecordProperty("max_position_error_m", std::to_string(max_pos));
  RecordProperty("max_heading_error_deg", std::to_string(max_head / kDeg));
  RecordProperty("max_attitude_error_deg", std::to_string(max_att / kDeg));
}

INSTANTIATE_TEST_SUITE_P(Maneuvers, ReferenceAgreement, ::testing::ValuesIn(all_maneuvers()),
                         [](const ::testing::TestParamInfo<Maneuver>& info) {
                           return info.param.name;
                         });

}  // namespace

// Physics that cannot cheat (issue 16): with no thrust and no current the vehicle's mechanical
// energy — the kinetic energy of the rigid body AND of the water it carries (added mass),
// E_k = 1/2 nu^T (M_RB + M_A) nu, plus the potential of weight and buoyancy,
// U = -W z_G + B z_B (NED: z down; z_G, z_B the world depths of the centres of gravity and
// buoyancy) — can only be lost to damping: Fossen's Coriolis terms C_RB and C_A do no work
// (nu^T C(nu) nu = 0) and D is positive. An integrator or a term that creates energy shows up
// here as an increase between two control steps. 1000 random initial states in 6 DOF (roll,
// pitch, all six velocities), DeepLeng and a variant with a large off-diagonal added mass, 20
// control steps each; also the planar mode (no restoring terms there).
#include <gtest/gtest.h>

#include <cmath>

#include "docksim/kinematics.h"
#include "docksim/random.h"
#include "docksim/simulator.h"
#include "support/test_vehicles.h"

using namespace docksim;

namespace {

std::shared_ptr<const Model> make(const VehicleDef& v, Mode mode) {
  SimDef sim;
  sim.mode = mode;
  return compile_model(v, CurrentDef{}, sim);
}

double mechanical_energy(const Model& m, const State& s) {
  const Vec6 n = nu(m, s);
  const double kinetic = 0.5 * n.dot((m.hydro.M_RB + m.hydro.M_A) * n);
  if (m.sim.mode == Mode::kPlanar) return kinetic;  // depth, roll and pitch are held
  const Mat3 R = s.body.q_WB.toRotationMatrix();
  const double z_G = s.body.p_W.z() + (R * m.hydro.r_g).z(), z_B = s.body.p_W.z() + (R * m.hydro.r_b).z();
  return kinetic - m.hydro.W * z_G + m.hydro.B * z_B;
}

struct Worst {
  double rise = -1e300;  // largest E_{k+1} - E_k seen [J]
  double dissipated = 0;  // total E_0 - E_end over all runs [J]
};

Worst run_states(const VehicleDef& v, Mode mode, int states, std::uint64_t seed) {
  auto model = make(v, mode);
  Simulator sim(model);
  Rng rng(seed);
  const std::vector<double> off(v.thrusters.size(), 0.0);
  Worst w;
  for (int k = 0; k < states; ++k) {
    Vec6 eta0, nu0;
    eta0 << 0, 0, 20, uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6), uniform(rng, -3.1, 3.1);
    nu0 << uniform(rng, -1.5, 1.5), uniform(rng, -0.8, 0.8), uniform(rng, -0.8, 0.8), uniform(rng, -1.0, 1.0),
        uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5);
    State s = sim.reset(eta0, nu0, 1);
    double e = mechanical_energy(*model, s);
    const double e0 = e;
    for (int step = 0; step < 20; ++step) {
      sim.step(s, off);
      EXPECT_EQ(s.status, SimStatus::kOk);
      const double next = mechanical_energy(*model, s);
      w.rise = std::max(w.rise, next - e);
      e = next;
    }
    w.dissipated += e0 - e;
  }
  return w;
}

}  // namespace

TEST(Energy, NeverRisesWithoutThrustOrCurrent6Dof) {
  const Worst w = run_states(test::deepleng(), Mode::kSixDof, 1000, 11);
  EXPECT_LE(w.rise, 0.0) << "the largest rise of E between two control steps";
  EXPECT_GT(w.dissipated, 0.0);
}

TEST(Energy, NeverRisesWithoutThrustOrCurrentPlanar) {
  const Worst w = run_states(test::deepleng(), Mode::kPlanar, 1000, 12);
  EXPECT_LE(w.rise, 0.0) << "the largest rise of E between two control steps";
  EXPECT_GT(w.dissipated, 0.0);
}

// A vehicle the tests never saw: strong symmetric coupling in the added mass (sway-yaw and
// heave-pitch, as a hull with fins far aft would have), not neutrally buoyant.
TEST(Energy, NeverRisesWithCoupledAddedMass) {
  VehicleDef v = test::deepleng();
  v.added_mass(1, 5) = v.added_mass(5, 1) = 12.0;
  v.added_mass(2, 4) = v.added_mass(4, 2) = -12.0;
  v.neutrally_buoyant = false;
  const Worst w = run_states(v, Mode::kSixDof, 300, 13);
  EXPECT_LE(w.rise, 0.0) << "the largest rise of E between two control steps";
}

// The check can fail: UUV Simulator's signed forward-speed term (facts.md) turns the surge damping
// negative in reverse, and a vehicle with it gains energy backing up.
TEST(Energy, TheCheckSeesTheEnergyASignedForwardSpeedTermCreates) {
  VehicleDef v = test::deepleng();
  v.damping.forward_speed_term = ForwardSpeedTerm::kSigned;
  v.damping.linear(0, 0) = 1.0;  // weak linear damping: the signed term wins below u = -0.07 m/s
  const Worst w = run_states(v, Mode::kPlanar, 200, 14);
  EXPECT_GT(w.rise, 1.0) << "expected energy from nowhere, in joules";
}

// docksim — Model: everything constant during a run, compiled once (MuJoCo's mjModel).
#pragma once

#include <memory>
#include <string>

#include "docksim/current.h"
#include "docksim/hydrodynamics.h"
#include "docksim/mesh.h"
#include "docksim/station.h"
#include "docksim/types.h"
#include "docksim/vehicle.h"

namespace docksim {

struct SimDef {
  Mode mode = Mode::kSixDof;
  double physics_step = 0.01;    // Bullet substep h [s] (> 0)
  double control_step = 0.5;     // command hold time [s]; an integer multiple of physics_step
  double water_density = 1028.0; // rho [kg/m^3]
  double gravity = 9.81;         // g [m/s^2]
  bool free_motion = true;       // far from collision objects, step without Bullet's world
                                 // (simulator.h; bit-identical, faster); false: always Bullet
};
SimDef default_sim_def();

// The one check of the two time steps (scenario reader, compile_model, docksim simulate): both
// finite and > 0, physics_step dividing control_step, and at most kMaxSubstepsPerControl
// substeps per control step (an hour-long control step at 0.1 ms would be 3.6e7 substeps: a
// hang, not a simulation). Returns the problem in words, or "" if none.
inline constexpr long kMaxSubstepsPerControl = 100000;
inline constexpr double kLongEpisodeSubsteps = 1e7;  // the scenario reader warns above this per episode
std::string time_step_problem(double control_step, double physics_step);

// The vehicle's dynamics as the simulator integrates them: Fossen's model and what Bullet
// believes the body weighs (Model::bullet_mass/inertia). compile_model derives the vehicle file's;
// an episode with scaled coefficients its own (Simulator::reset).
struct BodyDynamics {
  HydroModel hydro;
  double bullet_mass = 0.0;
  Vec3 bullet_inertia = Vec3::Zero();
};
// Throws std::invalid_argument unless both scales are finite and > 0.
BodyDynamics body_dynamics(const VehicleDef& vehicle, const SimDef& sim, const CoefficientScale& scale = {});

struct Model {
  VehicleDef vehicle;
  CurrentDef current;
  SimDef sim;
  StationDef station;                      // station pose and docking geometry
  std::vector<TriangleMesh> static_meshes; // world-frame collision geometry (the station)
  // Derived, filled by compile_model:
  HydroModel hydro;
  Eigen::Matrix<double, 6, Eigen::Dynamic> allocation;  // thrust_allocation(vehicle)
  int substeps_per_control = 0;  // control_step / physics_step
  double bullet_mass = 0.0;      // m_b = m + M_A(0,0)   [kg]   (what contacts see)
  Vec3 bullet_inertia = Vec3::Zero();  // diag(I_o) + diag(M_A rotational) [kg m^2]
};

// Checks the definitions (throws std::invalid_argument naming the field) and derives the rest.
std::shared_ptr<const Model> compile_model(VehicleDef vehicle, CurrentDef current, SimDef sim,
                                           StationDef station = {}, std::vector<TriangleMesh> static_meshes = {});

}  // namespace docksim

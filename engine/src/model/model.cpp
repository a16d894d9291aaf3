#include "docksim/model.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

SimDef default_sim_def() { return SimDef{}; }

std::string time_step_problem(double control_step, double physics_step) {
  if (!(physics_step > 0.0) || !std::isfinite(physics_step))
    return fmt::format("physics_step must be finite and > 0 (got {:g})", physics_step);
  if (!(control_step > 0.0) || !std::isfinite(control_step))
    return fmt::format("control_step must be finite and > 0 (got {:g})", control_step);
  const double ratio = control_step / physics_step;
  const double n = std::round(ratio);
  if (n < 1.0 || std::fabs(ratio - n) > 1e-9 * ratio)
    return fmt::format("physics_step must divide the control step (got physics_step {:g} s, control_step {:g} s)",
                       physics_step, control_step);
  if (n > static_cast<double>(kMaxSubstepsPerControl))
    return fmt::format("too many physics steps per control step (got {:g} s / {:g} s = {:g}, expected at most {})",
                       control_step, physics_step, n, kMaxSubstepsPerControl);
  return "";
}

BodyDynamics body_dynamics(const VehicleDef& vehicle, const SimDef& sim, const CoefficientScale& scale) {
  for (const double f : {scale.added_mass, scale.damping})
    if (!(f > 0.0) || !std::isfinite(f))
      throw std::invalid_argument(fmt::format("coefficient scale factors must be finite and > 0 (got added_mass {:g}, "
                                              "damping {:g})", scale.added_mass, scale.damping));
  VehicleDef v = vehicle;  // (scaling by 1 is exact: the nominal case is the vehicle file's bit for bit)
  v.added_mass *= scale.added_mass;
  v.damping.linear *= scale.damping;
  v.damping.forward_speed *= scale.damping;
  v.damping.quadratic *= scale.damping;
  BodyDynamics d;
  d.hydro = make_hydro_model(v, sim.water_density, sim.gravity);
  // What Bullet believes the body weighs (seen by contacts only): surge mass including the
  // surge added mass, and the rotational inertia about the origin with its added inertia.
  const Mat6& M_RB = d.hydro.M_RB;
  const Mat6& M_A = d.hydro.M_A;
  d.bullet_mass = M_RB(0, 0) + M_A(0, 0);
  d.bullet_inertia = Vec3(M_RB(3, 3) + M_A(3, 3), M_RB(4, 4) + M_A(4, 4), M_RB(5, 5) + M_A(5, 5));
  return d;
}

std::shared_ptr<const Model> compile_model(VehicleDef vehicle, CurrentDef current, SimDef sim, StationDef station,
                                           std::vector<TriangleMesh> static_meshes) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (const std::string why = time_step_problem(sim.control_step, sim.physics_step); !why.empty()) bad(why);
  const double n = std::round(sim.control_step / sim.physics_step);
  if (!(sim.water_density > 0.0)) bad(fmt::format("water density must be > 0 (got {:g})", sim.water_density));
  if (vehicle.thrusters.empty()) bad("the vehicle has no thrusters");
  if (!(vehicle.hull.length > 0.0 && vehicle.hull.diameter > 0.0)) bad("the vehicle has no hull dimensions");

  auto m = std::make_shared<Model>();
  m->vehicle = std::move(vehicle);
  m->current = current;
  m->sim = sim;
  m->station = std::move(station);
  m->static_meshes = std::move(static_meshes);
  BodyDynamics d = body_dynamics(m->vehicle, sim);
  m->hydro = std::move(d.hydro);
  m->bullet_mass = d.bullet_mass;
  m->bullet_inertia = d.bullet_inertia;
  m->allocation = thrust_allocation(m->vehicle);
  m->substeps_per_control = static_cast<int>(n);
  return m;
}

}  // namespace docksim

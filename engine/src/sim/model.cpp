#include "docksim/model.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace docksim {

SimDef default_sim_def() { return SimDef{}; }

std::shared_ptr<const Model> compile_model(VehicleDef vehicle, CurrentDef current, SimDef sim, StationDef station,
                                           std::vector<TriangleMesh> static_meshes) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(sim.physics_step > 0.0) || !std::isfinite(sim.physics_step))
    bad(fmt::format("physics_step must be > 0 (got {:g})", sim.physics_step));
  if (!(sim.control_step > 0.0) || !std::isfinite(sim.control_step))
    bad(fmt::format("control_step must be > 0 (got {:g})", sim.control_step));
  const double ratio = sim.control_step / sim.physics_step;
  const double n = std::round(ratio);
  if (n < 1.0 || std::fabs(ratio - n) > 1e-9 * ratio)
    bad(fmt::format("control_step {:g} s is not an integer multiple of physics_step {:g} s",
                    sim.control_step, sim.physics_step));
  if (!(sim.water_density > 0.0)) bad(fmt::format("water density must be > 0 (got {:g})", sim.water_density));
  if (vehicle.thrusters.empty()) bad("the vehicle has no thrusters");
  if (!(vehicle.hull.length > 0.0 && vehicle.hull.diameter > 0.0)) bad("the vehicle has no hull dimensions");

  auto m = std::make_shared<Model>();
  m->vehicle = std::move(vehicle);
  m->current = current;
  m->sim = sim;
  m->station = std::move(station);
  m->static_meshes = std::move(static_meshes);
  m->hydro = make_hydro_model(m->vehicle, sim.water_density, sim.gravity);
  m->allocation = thrust_allocation(m->vehicle);
  m->substeps_per_control = static_cast<int>(n);
  // What Bullet believes the body weighs (seen by contacts only): surge mass including the
  // surge added mass, and the rotational inertia about the origin with its added inertia.
  const Mat6& M_RB = m->hydro.M_RB;
  const Mat6& M_A = m->hydro.M_A;
  m->bullet_mass = M_RB(0, 0) + M_A(0, 0);
  m->bullet_inertia = Vec3(M_RB(3, 3) + M_A(3, 3), M_RB(4, 4) + M_A(4, 4), M_RB(5, 5) + M_A(5, 5));
  return m;
}

}  // namespace docksim

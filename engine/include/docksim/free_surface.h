// docksim — the free surface. docksim's hydrodynamics assume a fully submerged hull: constant
// buoyancy (the whole displaced volume) and constant added mass, with no waves and no surface
// effects. It does not model a hull leaving the water; instead a run ends where that would
// begin: when any part of the hull (the capsule of VehicleDef::hull; the hull centre for a vehicle
// without one) reaches the water's surface, world z = 0 (NED: z is depth, positive down).
//   - 6-DOF episodes end with reason `surfaced` (and the workspace violation's reward), env.h;
//   - `docksim simulate` ends the trajectory there with a warning;
//   - start poses (simulate --start, DockingEnv::reset_to) with the hull out of the water are refused.
// In planar mode the depth is fixed: the start pose is checked, and nothing can change it later.
#pragma once

#include "docksim/types.h"
#include "docksim/vehicle.h"

namespace docksim {

// [m] world z of the hull's highest point (the smallest z) for the body at p_W with attitude q_WB.
double hull_top_z(const HullDef& hull, const Vec3& p_W, const Quat& q_WB);

// True when part of the hull is at or above the surface (hull_top_z <= 0).
inline bool hull_breaks_surface(const HullDef& hull, const Vec3& p_W, const Quat& q_WB) {
  return hull_top_z(hull, p_W, q_WB) <= 0.0;
}

}  // namespace docksim

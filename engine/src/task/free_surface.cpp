// docksim — the free surface (free_surface.h).
#include "docksim/free_surface.h"

#include <algorithm>
#include <cmath>

namespace docksim {

double hull_top_z(const HullDef& hull, const Vec3& p_W, const Quat& q_WB) {
  // A capsule: the segment of half-length max(0, L/2 - r) along body x through the hull centre,
  // swept by a sphere of radius r. Its highest point lies above the higher end of the segment.
  const double r = 0.5 * hull.diameter;
  const double half_axis = std::max(0.0, 0.5 * hull.length - r);
  const Vec3 c_W = p_W + q_WB * hull.center_B;
  const double dz = std::abs((q_WB * Vec3(half_axis, 0.0, 0.0)).z());
  return c_W.z() - dz - r;
}

}  // namespace docksim

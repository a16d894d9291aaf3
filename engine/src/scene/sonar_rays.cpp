#include "docksim/sonar_rays.h"

namespace docksim {

std::vector<RenderPolyline> sonar_ray_polylines(const SonarDef& def, const Eigen::Vector3d& p_W,
                                                const Eigen::Matrix3d& R_WB, std::span<const double> ranges,
                                                const SonarRayStyle& style) {
  const SonarBeams beams = sonar_beams(def);
  DOCKSIM_DEMAND(ranges.size() == beams.directions_B.size());
  const Eigen::Vector3d o_W = p_W + R_WB * def.position_B;
  std::vector<RenderPolyline> out;
  out.reserve(ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const bool hit = ranges[i] < def.max_range;
    if (!hit && !style.draw_misses) continue;
    RenderPolyline& line = out.emplace_back();
    line.points = {o_W, o_W + ranges[i] * (R_WB * beams.directions_B[i])};
    line.rgba = hit ? style.hit_rgba : style.miss_rgba;
    line.width_px = style.width_px;
    line.start_marker = false;
    line.end_marker = hit;
    line.end_rgba = style.hit_rgba;
    line.marker_px = style.hit_marker_px;
  }
  return out;
}

}  // namespace docksim

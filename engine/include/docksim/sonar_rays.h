// docksim — sonar scans as polylines for the renderer (docksim/render.h): one ray per beam. The
// figures' code (engine/src/scene/sonar_rays.cpp, library docksim_scene), not the sonar's.
//
// Beam i of a scan taken with the body at p_W, R_WB runs from the beam origin
//   o_W = p_W + R_WB position_B   to   o_W + range_i R_WB d_B,i
// (d_B,i: sonar_beams(def)). A beam that hit (range < max_range) is drawn in hit_rgba with a
// marker at the hit point; a beam with no return is drawn to max_range in miss_rgba without a
// marker (or left out). No OSMesa here: the result goes into RenderScene::polylines.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "docksim/render.h"
#include "docksim/sonar.h"

namespace docksim {

struct SonarRayStyle {
  Eigen::Vector4f hit_rgba{1.0f, 0.32f, 0.16f, 1.0f};   // beams with a return, and their hit markers
  Eigen::Vector4f miss_rgba{0.55f, 0.75f, 0.85f, 0.45f}; // beams with no return (blended)
  float width_px = 1.0f;        // [px] line width in the output image
  float hit_marker_px = 2.5f;   // [px] radius of the marker at a hit
  bool draw_misses = true;      // false: beams with no return are left out
};

// One polyline per drawn beam; ranges.size() must equal def.beams (checked: a failure aborts).
// Throws like Sonar's constructor for a bad def.
std::vector<RenderPolyline> sonar_ray_polylines(const SonarDef& def, const Eigen::Vector3d& p_W,
                                                const Eigen::Matrix3d& R_WB, std::span<const double> ranges,
                                                const SonarRayStyle& style = {});

}  // namespace docksim

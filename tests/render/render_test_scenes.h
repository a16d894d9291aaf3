// Procedural meshes and scenes for the renderer tests (mesh files are another module's job).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "docksim/render.h"

namespace docksim::render_test {

// Axis-aligned box centred at c_W with half sides half [m].
RenderMesh make_box(const Eigen::Vector3d& c_W, const Eigen::Vector3d& half,
                    const Eigen::Vector4f& rgba);

// Surface of revolution about the x axis of frame X_WS: profile points (x, radius) [m],
// `sides` facets around; a radius of 0 closes the surface at that end.
RenderMesh make_revolution(const std::vector<Eigen::Vector2d>& profile, int sides,
                           const Eigen::Isometry3d& X_WS, const Eigen::Vector4f& rgba);

// Pyramid with its apex at apex_W, opening along -x: base at x = apex.x - depth, half widths
// depth*tan(half_y) and depth*tan(half_z) — the paper's docking region.
RenderMesh make_docking_pyramid(const Eigen::Vector3d& apex_W, double depth, double half_y,
                                double half_z, const Eigen::Vector4f& rgba);

// The paper's docking scene: funnel station at (0, 0, 2) opening -x, docking pyramid,
// workspace |x|, |y| <= 9 m, seabed at 5 m, four trajectories from the quadrants (three docked,
// one failed), a DeepLeng-like hull at X_WB, a current arrow.
RenderScene docking_scene(const Eigen::Isometry3d& X_WB);

// A vehicle pose on the first trajectory of docking_scene (0 <= t <= 1 along it).
Eigen::Isometry3d pose_on_first_trajectory(double t);

}  // namespace docksim::render_test

// Procedural meshes and scenes for the renderer tests (mesh files are another module's job).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "docksim/render.h"
#include "docksim/render_shapes.h"

namespace docksim::render_test {

// Procedural shapes now live in the library (docksim/render_shapes.h).
using docksim::make_box;
using docksim::make_docking_pyramid;

// Surface of revolution about the x axis of frame X_WS (docksim::make_revolution with an
// Isometry3d).
RenderMesh make_revolution(const std::vector<Eigen::Vector2d>& profile, int sides,
                           const Eigen::Isometry3d& X_WS, const Eigen::Vector4f& rgba);

// The paper's docking scene: funnel station at (0, 0, 2) opening -x, docking pyramid,
// workspace |x|, |y| <= 9 m, seabed at 5 m, four trajectories from the quadrants (three docked,
// one failed), a DeepLeng-like hull at X_WB, a current arrow.
RenderScene docking_scene(const Eigen::Isometry3d& X_WB);

// A vehicle pose on the first trajectory of docking_scene (0 <= t <= 1 along it).
Eigen::Isometry3d pose_on_first_trajectory(double t);

}  // namespace docksim::render_test

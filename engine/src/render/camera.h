// docksim render — camera fitting and the view/projection matrices (no GL here).
//
// make_view() turns a CameraDef and the scene bounds into the matrices render() loads into GL and
// project() applies in software, so the two can never disagree. Geometry is drawn relative to
// ViewSetup::origin_W (the fitted centre) so float32 vertices keep their precision far from the
// world origin.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "docksim/render.h"

namespace docksim::render_detail {

struct ViewSetup {
  int width = 0, height = 0;  // [px] output image
  Eigen::Vector3d origin_W;   // [m] world point drawn at local (0, 0, 0)
  Eigen::Vector3d eye_W;      // [m] camera position
  Eigen::Vector3d forward_W;  // unit viewing direction
  Eigen::Matrix4d view;       // eye coordinates from local coordinates (p_W - origin_W)
  Eigen::Matrix4d proj;       // clip coordinates from eye coordinates (GL conventions)
  bool orthographic = true;
  double metres_per_px = 0.0;             // [m/px] output pixels, orthographic only
  double fog_start = 0.0, fog_end = 1.0;  // [m] eye distances of GL linear fog
  Eigen::AlignedBox3d content_W;          // [m] the bounds that were fitted
  double extent_m = 1.0;                  // [m] largest side of content_W (>0)
  Eigen::Vector2d seabed_centre_W;        // [m] (x, y) centre of the drawn seabed slab
  Eigen::Vector2d seabed_half_m{1, 1};    // [m] half sides (x, y) of the drawn seabed slab
};

// Validates width/height/samples (std::invalid_argument naming the value).
void check_camera(const CameraDef& camera);

// Bounds of everything drawn except the seabed and the points, plus fit_extra_W; a unit box at
// the origin for an empty scene.
Eigen::AlignedBox3d scene_bounds(const RenderScene& scene);

ViewSetup make_view(const RenderScene& scene, const CameraDef& camera);

// Continuous pixel (col, row), row 0 at the top; NaN behind a perspective camera.
Eigen::Vector2d to_pixel(const ViewSetup& view, const Eigen::Vector3d& p_W);

// Largest 1, 2 or 5 x 10^k not above x (x > 0).
double nice_floor(double x);

}  // namespace docksim::render_detail

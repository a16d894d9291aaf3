// docksim — procedural meshes for the renderer: boxes, surfaces of revolution (hulls, funnels),
// capsules and lofts of rectangles (the docking triangle/pyramid and its goal tolerance).
//
// A frame F is given as (R_WF, p_WF): p_W = p_WF + R_WF p_F, world NED, metres. Like render.h,
// this header holds no over-aligned Eigen types.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "docksim/render.h"

namespace docksim {

// Axis-aligned box centred at c_W with half sides `half` [m].
RenderMesh make_box(const Eigen::Vector3d& c_W, const Eigen::Vector3d& half,
                    const Eigen::Vector4f& rgba);

// Surface of revolution about the x axis of frame F: profile points (x, radius) [m] in F, `sides`
// facets around (>= 3); a radius of 0 closes the surface at that point.
RenderMesh make_revolution(const std::vector<Eigen::Vector2d>& profile, int sides,
                           const Eigen::Matrix3d& R_WF, const Eigen::Vector3d& p_WF,
                           const Eigen::Vector4f& rgba);

// A capsule along the x axis of F (a vehicle hull: cylinder with hemispherical ends) of overall
// length and diameter [m], centred at center_F. A length below the diameter gives a sphere.
RenderMesh make_capsule(double length, double diameter, const Eigen::Vector3d& center_F,
                        const Eigen::Matrix3d& R_WF, const Eigen::Vector3d& p_WF,
                        const Eigen::Vector4f& rgba, int sides = 32);

// One cross-section of a loft: the rectangle |y| <= half_y, |z| <= half_z at x in F [m].
struct LoftSection {
  double x = 0.0;
  double half_y = 0.0;
  double half_z = 0.0;
};

// The solid through the sections in order (sides and both end caps). If every half_z is 0 the
// result is the flat polygon in the z = 0 plane of F instead (a planar docking triangle).
RenderMesh make_loft(const std::vector<LoftSection>& sections, const Eigen::Matrix3d& R_WF,
                     const Eigen::Vector3d& p_WF, const Eigen::Vector4f& rgba);

// Pyramid with its apex at apex_W, opening along world -x: base at x = apex.x - depth, half
// widths depth*tan(half_y) and depth*tan(half_z) [m, rad] — the paper's docking region.
RenderMesh make_docking_pyramid(const Eigen::Vector3d& apex_W, double depth, double half_y,
                                double half_z, const Eigen::Vector4f& rgba);

}  // namespace docksim

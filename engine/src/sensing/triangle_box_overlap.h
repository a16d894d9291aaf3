// docksim sensing — exact triangle / axis-aligned box overlap (internal).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace docksim::sensing {

// True if the closed triangle (a, b, c) and the closed box centre +- half intersect (touching
// counts). Separating axis test of Akenine-Moller, "Fast 3D triangle-box overlap testing"
// (J. Graphics Tools 6(1), 2001): the 3 box normals, the triangle normal and the 9 cross
// products of box normals with triangle edges. Degenerate triangles are handled (a zero axis
// never separates), in double precision throughout.
bool triangle_box_overlap(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                          const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace docksim::sensing

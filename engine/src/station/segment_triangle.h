// docksim — the distance between a segment and a triangle (Ericson, Real-Time Collision
// Detection, 5.1.5 and 5.1.9): 0 if the segment crosses the triangle, else the smallest of the
// end points' distances to the triangle and the segment's distances to the triangle's edges.
// Pure Eigen; private to station/.
#pragma once

#include <array>

#include "docksim/types.h"

namespace docksim {

double point_triangle_distance(const Vec3& p, const std::array<Vec3, 3>& t);
double segment_segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2);
double segment_triangle_distance(const Vec3& a, const Vec3& b, const std::array<Vec3, 3>& t);

}  // namespace docksim

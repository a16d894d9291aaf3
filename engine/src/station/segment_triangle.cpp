#include "station/segment_triangle.h"

#include <algorithm>
#include <cmath>

namespace docksim {

double point_triangle_distance(const Vec3& p, const std::array<Vec3, 3>& tri) {
  // Ericson 5.1.5: the closest point by Voronoi regions.
  const Vec3 &a = tri[0], &b = tri[1], &c = tri[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double denom = 1.0 / (va + vb + vc);
  if (!std::isfinite(denom)) return std::min({(p - a).norm(), (p - b).norm(), (p - c).norm()});  // degenerate
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

double segment_segment_distance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  // Ericson 5.1.9, with the degenerate cases.
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-300 && e <= 1e-300) return r.norm();
  if (a <= 1e-300) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

double segment_triangle_distance(const Vec3& a, const Vec3& b, const std::array<Vec3, 3>& t) {
  // Crossing: the end points on opposite sides of the plane and the crossing point inside.
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double da = n.dot(a - t[0]), db = n.dot(b - t[0]);
  if (n.squaredNorm() > 0 && ((da <= 0 && db >= 0) || (da >= 0 && db <= 0)) && da != db) {
    const Vec3 x = a + (da / (da - db)) * (b - a);
    const Vec3 c0 = (t[1] - t[0]).cross(x - t[0]), c1 = (t[2] - t[1]).cross(x - t[1]),
               c2 = (t[0] - t[2]).cross(x - t[2]);
    if (c0.dot(n) >= 0 && c1.dot(n) >= 0 && c2.dot(n) >= 0) return 0.0;
  }
  double d = std::min(point_triangle_distance(a, t), point_triangle_distance(b, t));
  for (int i = 0; i < 3; ++i) d = std::min(d, segment_segment_distance(a, b, t[i], t[(i + 1) % 3]));
  return d;
}

}  // namespace docksim

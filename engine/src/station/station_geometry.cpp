#include "docksim/station_geometry.h"

#include "station/segment_triangle.h"

#include <algorithm>
#include <cmath>

namespace docksim {

namespace {

// Moller-Trumbore: the ray o + t d hits triangle (a, b, c) at some t > 0.
bool ray_hits(const Vec3& o, const Vec3& d, const std::array<Vec3, 3>& tri) {
  const Vec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::fabs(det) < 1e-300) return false;
  const double inv = 1.0 / det;
  const Vec3 s = o - tri[0];
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) * inv > 0.0;
}

// Sutherland-Hodgman: keeps the part of a convex polygon with dot(n, p) <= offset.
std::vector<Vec3> clip(const std::vector<Vec3>& poly, const Vec3& n, double offset) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec3& a = poly[i];
    const Vec3& b = poly[(i + 1) % poly.size()];
    const double da = n.dot(a) - offset, db = n.dot(b) - offset;
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Distance from p to a convex polygon of the plane (0 inside), degenerate polygons included.
double polygon_distance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  double area2 = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (std::fabs(area2) > 1e-18) {
    bool inside = true;
    for (std::size_t i = 0; i < poly.size() && inside; ++i) {
      const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i], r = p - poly[i];
      inside = (e.x() * r.y() - e.y() * r.x()) * area2 >= 0.0;
    }
    if (inside) return 0.0;
  }
  double d = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

}  // namespace

StationGeometry::StationGeometry(const TriangleMesh& mesh_W, const StationFrame& frame) {
  tris_.reserve(mesh_W.triangles.size());
  for (const auto& t : mesh_W.triangles) {
    std::array<Vec3, 3> tri;
    Eigen::AlignedBox3d box;
    for (int k = 0; k < 3; ++k) {
      tri[static_cast<std::size_t>(k)] = frame.to_station(mesh_W.vertices[static_cast<std::size_t>(t(k))]);
      box.extend(tri[static_cast<std::size_t>(k)]);
    }
    tris_.push_back(tri);
    boxes_.push_back(box);
    bounds_S_.extend(box);
  }
  if (tris_.empty()) return;
  const std::size_t n = std::clamp<std::size_t>(tris_.size() / 8, 1, 4096);
  bin_x0_ = bounds_S_.min().x();
  bin_w_ = std::max(bounds_S_.sizes().x() / static_cast<double>(n), 1e-9);
  bins_.resize(n);
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    const auto lo = static_cast<std::size_t>(std::clamp((boxes_[i].min().x() - bin_x0_) / bin_w_, 0.0, double(n - 1)));
    const auto hi = static_cast<std::size_t>(std::clamp((boxes_[i].max().x() - bin_x0_) / bin_w_, 0.0, double(n - 1)));
    for (std::size_t k = lo; k <= hi; ++k) bins_[k].push_back(static_cast<std::uint32_t>(i));
  }
}

int StationGeometry::crossings(const Vec3& o, const Vec3& d) const {
  int n = 0;
  for (const auto& t : tris_) n += ray_hits(o, d, t) ? 1 : 0;
  return n;
}

bool StationGeometry::hits_at_x(const Vec3& o, const Vec3& d) const {
  if (bins_.empty() || o.x() < bounds_S_.min().x() || o.x() > bounds_S_.max().x()) return false;
  const auto k = static_cast<std::size_t>(
      std::clamp((o.x() - bin_x0_) / bin_w_, 0.0, static_cast<double>(bins_.size() - 1)));
  for (std::uint32_t i : bins_[k]) {
    const Eigen::AlignedBox3d& b = boxes_[i];
    if (o.x() < b.min().x() || o.x() > b.max().x()) continue;
    if (ray_hits(o, d, tris_[i])) return true;
  }
  return false;
}

bool StationGeometry::enclosed(const Vec3& p) const {
  for (const Vec3& d : {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)})
    if (!hits_at_x(p, d)) return false;
  return true;
}

bool StationGeometry::inside_material(const Vec3& p) const {
  // Skew directions so that a ray does not run along an edge or a facet of a regular mesh.
  const Vec3 dirs[3] = {Vec3(1.0, 0.0137, 0.0291).normalized(), Vec3(-0.0213, 1.0, 0.0071).normalized(),
                        Vec3(0.0173, -0.0311, 1.0).normalized()};
  int odd = 0;
  for (const Vec3& d : dirs) odd += crossings(p, d) % 2;
  return odd >= 2;
}

std::optional<std::size_t> StationGeometry::capture_overlap(const CaptureVolumeDef& c, double eps) const {
  if (!c.defined()) return std::nullopt;
  const Vec3 ex = Vec3::UnitX();
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    std::vector<Vec3> poly(tris_[i].begin(), tris_[i].end());
    if (c.shape == CaptureVolumeDef::Shape::kCylinder) {
      poly = clip(clip(poly, ex, c.x_max - eps), -ex, -(c.x_min + eps));
      if (poly.empty()) continue;
      std::vector<Eigen::Vector2d> yz;
      for (const Vec3& p : poly) yz.emplace_back(p.y(), p.z());
      if (polygon_distance(c.axis_yz, yz) < c.radius - eps) return i;
    } else {
      for (int a = 0; a < 3 && !poly.empty(); ++a) {
        const Vec3 e = Vec3::Unit(a);
        poly = clip(poly, e, c.max_S(a) - eps);
        if (!poly.empty()) poly = clip(poly, -e, -(c.min_S(a) + eps));
      }
      if (!poly.empty()) return i;
    }
  }
  return std::nullopt;
}

bool StationGeometry::capsule_cuts(const Vec3& a_S, const Vec3& b_S, double r) const {
  Eigen::AlignedBox3d box(a_S.cwiseMin(b_S), a_S.cwiseMax(b_S));
  box.min().array() -= r;
  box.max().array() += r;
  for (std::size_t i = 0; i < tris_.size(); ++i)
    if (boxes_[i].intersects(box) && segment_triangle_distance(a_S, b_S, tris_[i]) < r) return true;
  return false;
}

bool StationGeometry::capsule_overlaps(const Vec3& a_S, const Vec3& b_S, double r) const {
  return capsule_cuts(a_S, b_S, r) || inside_material(0.5 * (a_S + b_S));
}

}  // namespace docksim

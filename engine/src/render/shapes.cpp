// docksim render — procedural meshes. See docksim/render_shapes.h.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "docksim/render_shapes.h"

namespace docksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

RenderMesh make_box(const Eigen::Vector3d& c, const Eigen::Vector3d& h,
                    const Eigen::Vector4f& rgba) {
  RenderMesh m;
  m.rgba = rgba;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(c + Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                             (i & 4) ? h.z() : -h.z()));
  const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

RenderMesh make_revolution(const std::vector<Eigen::Vector2d>& profile, int sides,
                           const Eigen::Matrix3d& R_WF, const Eigen::Vector3d& p_WF,
                           const Eigen::Vector4f& rgba) {
  if (sides < 3) throw std::invalid_argument("make_revolution: sides must be >= 3");
  RenderMesh m;
  m.rgba = rgba;
  std::vector<std::vector<int>> rings;
  for (const auto& p : profile) {
    std::vector<int> ring;
    const int n = p.y() > 0 ? sides : 1;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * k / sides;
      ring.push_back(int(m.vertices.size()));
      m.vertices.push_back(p_WF +
                           R_WF * Eigen::Vector3d(p.x(), p.y() * std::cos(a), p.y() * std::sin(a)));
    }
    rings.push_back(ring);
  }
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    const auto &a = rings[i], &b = rings[i + 1];
    if (a.size() == 1 && b.size() == 1) continue;
    for (int k = 0; k < sides; ++k) {
      const int k1 = (k + 1) % sides;
      if (a.size() == 1)
        m.triangles.emplace_back(a[0], b[k1], b[k]);
      else if (b.size() == 1)
        m.triangles.emplace_back(a[k], a[k1], b[0]);
      else {
        m.triangles.emplace_back(a[k], a[k1], b[k1]);
        m.triangles.emplace_back(a[k], b[k1], b[k]);
      }
    }
  }
  return m;
}

RenderMesh make_capsule(double length, double diameter, const Eigen::Vector3d& center_F,
                        const Eigen::Matrix3d& R_WF, const Eigen::Vector3d& p_WF,
                        const Eigen::Vector4f& rgba, int sides) {
  const double r = 0.5 * diameter, half = std::max(0.5 * length - r, 0.0);
  std::vector<Eigen::Vector2d> profile;
  constexpr int kCap = 8;  // profile steps per hemisphere
  for (int i = 0; i <= kCap; ++i) {  // rear cap, from the tip to the cylinder
    const double a = 0.5 * kPi * i / kCap;
    profile.emplace_back(center_F.x() - half - r * std::cos(a), r * std::sin(a));
  }
  for (int i = 0; i <= kCap; ++i) {  // front cap, from the cylinder to the tip
    const double a = 0.5 * kPi * i / kCap;
    profile.emplace_back(center_F.x() + half + r * std::sin(a), r * std::cos(a));
  }
  profile.front().y() = profile.back().y() = 0.0;
  const Eigen::Vector3d offset(0, center_F.y(), center_F.z());
  return make_revolution(profile, sides, R_WF, p_WF + R_WF * offset, rgba);
}

RenderMesh make_loft(const std::vector<LoftSection>& sections, const Eigen::Matrix3d& R_WF,
                     const Eigen::Vector3d& p_WF, const Eigen::Vector4f& rgba) {
  RenderMesh m;
  m.rgba = rgba;
  const bool flat = std::all_of(sections.begin(), sections.end(),
                                [](const LoftSection& s) { return s.half_z == 0.0; });
  auto add = [&](double x, double y, double z) {
    m.vertices.push_back(p_WF + R_WF * Eigen::Vector3d(x, y, z));
    return int(m.vertices.size()) - 1;
  };
  if (flat) {  // a strip of quads in the z = 0 plane: vertices (-y, +y) per section
    for (const auto& s : sections) {
      add(s.x, -s.half_y, 0);
      add(s.x, s.half_y, 0);
    }
    for (int i = 0; i + 1 < int(sections.size()); ++i) {
      const int a = 2 * i, b = 2 * i + 2;
      m.triangles.emplace_back(a, a + 1, b + 1);
      m.triangles.emplace_back(a, b + 1, b);
    }
  } else {
    // Four corners per section, counter-clockwise in (y, z).
    for (const auto& s : sections) {
      add(s.x, -s.half_y, -s.half_z);
      add(s.x, s.half_y, -s.half_z);
      add(s.x, s.half_y, s.half_z);
      add(s.x, -s.half_y, s.half_z);
    }
    const int n = int(sections.size());
    for (int i = 0; i + 1 < n; ++i)
      for (int k = 0; k < 4; ++k) {
        const int a = 4 * i + k, a1 = 4 * i + (k + 1) % 4, b = a + 4, b1 = a1 + 4;
        m.triangles.emplace_back(a, a1, b1);
        m.triangles.emplace_back(a, b1, b);
      }
    if (n > 0)
      for (int base : {0, 4 * (n - 1)}) {
        m.triangles.emplace_back(base, base + 2, base + 1);
        m.triangles.emplace_back(base, base + 3, base + 2);
      }
  }
  // Drop triangles of zero area (a section of zero size, e.g. the apex).
  std::erase_if(m.triangles, [&](const Eigen::Vector3i& t) {
    return (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm() <
           1e-12;
  });
  return m;
}

RenderMesh make_docking_pyramid(const Eigen::Vector3d& apex_W, double depth, double half_y,
                                double half_z, const Eigen::Vector4f& rgba) {
  return make_loft({{0.0, 0.0, 0.0}, {-depth, depth * std::tan(half_y), depth * std::tan(half_z)}},
                   Eigen::Matrix3d::Identity(), apex_W, rgba);
}

}  // namespace docksim

// Geometry of a scenario's occupancy map: default bounds and obstacle triangle meshes.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "docksim/kinematics.h"
#include "scenario/scenario_internal.h"

namespace docksim {

namespace {

// Adds the quad corner, corner + u, corner + u + v, corner + v, wound as u x v.
void add_face(TriangleMesh& m, const Vec3& corner, const Vec3& u, const Vec3& v) {
  const int b = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {corner, corner + u, corner + u + v, corner + v});
  m.triangles.emplace_back(b, b + 1, b + 2);
  m.triangles.emplace_back(b, b + 2, b + 3);
}

}  // namespace

TriangleMesh box_mesh(const BoxObstacle& box) {
  const Mat3 R = quat_from_euler(0, 0, box.yaw).toRotationMatrix();
  const Vec3 ex = R.col(0) * (2 * box.half_extents.x()), ey = R.col(1) * (2 * box.half_extents.y()),
             ez = R.col(2) * (2 * box.half_extents.z());
  const Vec3 lo = box.center - 0.5 * (ex + ey + ez), hi = box.center + 0.5 * (ex + ey + ez);
  TriangleMesh m;  // outward winding: u x v points out of the box
  add_face(m, lo, ey, ex);   // z = lo
  add_face(m, lo, ex, ez);   // y = lo
  add_face(m, lo, ez, ey);   // x = lo
  add_face(m, hi, -ex, -ey);  // z = hi
  add_face(m, hi, -ez, -ex);  // y = hi
  add_face(m, hi, -ey, -ez);  // x = hi
  return m;
}

TriangleMesh cylinder_mesh(const CylinderObstacle& cyl) {
  // Facets no wider than ~0.3 m (at least 24), full height: few triangles, few Bullet bodies.
  const int n = std::max(24, static_cast<int>(std::ceil(2 * std::numbers::pi * cyl.radius / 0.3)));
  const int nz = 1;
  TriangleMesh m;
  const double z0 = cyl.center.z() - 0.5 * cyl.height;
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      m.vertices.emplace_back(cyl.center.x() + cyl.radius * std::cos(a), cyl.center.y() + cyl.radius * std::sin(a),
                              z0 + cyl.height * j / nz);
    }
  auto at = [&](int i, int j) { return j * n + (i % n); };
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));  // outward
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
    }
  // Caps: fans around the centres of the top (z0) and bottom faces.
  for (int cap = 0; cap < 2; ++cap) {
    const int centre = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(cyl.center.x(), cyl.center.y(), cap == 0 ? z0 : z0 + cyl.height);
    const int ring = cap == 0 ? 0 : nz;
    for (int i = 0; i < n; ++i) {
      if (cap == 0) m.triangles.emplace_back(centre, at(i + 1, ring), at(i, ring));
      else m.triangles.emplace_back(centre, at(i, ring), at(i + 1, ring));
    }
  }
  return m;
}

Eigen::AlignedBox3d default_map_bounds(const ScenarioDef& s, double margin) {
  const StationFrame frame = station_frame(s.station);
  const TaskDef& t = s.task;
  Vec3 lo = t.workspace_min_S, hi = t.workspace_max_S;
  if (s.sim.mode == Mode::kPlanar || !std::isfinite(lo.z()) || !std::isfinite(hi.z())) {
    // Planar: the body origin keeps the depth it starts at (the goal's, or a fixed spawn's).
    const double z = t.spawn.type == SpawnType::kFixed ? t.spawn.position_S.z() : s.station.docking.goal_S.z();
    lo.z() = z;
    hi.z() = z;
  }
  Eigen::AlignedBox3d b;
  for (int i = 0; i < 8; ++i)
    b.extend(frame.to_world(Vec3((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z())));
  b.min().array() -= margin;
  b.max().array() += margin;
  if (s.station_mesh_W) b.extend(s.station_mesh_W->bounds());
  for (const TriangleMesh& m : s.obstacle_meshes_W) b.extend(m.bounds());
  const MapSceneDef& scene = s.map_scene;
  if (scene.seabed_depth) {  // the layer's voxel centres lie within one voxel below the plane
    b.min().z() = std::min(b.min().z(), *scene.seabed_depth - scene.resolution);
    b.max().z() = std::max(b.max().z(), *scene.seabed_depth + scene.resolution);
  }
  if (scene.seabed_mesh) {
    const Eigen::AlignedBox3d sb = scene.seabed_mesh->bounds();
    b.min().z() = std::min(b.min().z(), sb.min().z() - scene.resolution);
    b.max().z() = std::max(b.max().z(), sb.max().z() + scene.resolution);
  }
  return b;
}

}  // namespace docksim

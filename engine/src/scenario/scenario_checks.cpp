// Checks of a scenario's geometry that need several sections at once: the workspace is not
// degenerate, spawns lie inside the workspace and clear of the station and of colliding
// obstacles and seabed, the goal is inside the workspace, and a sonar observation has sensors
// to observe. (The station mesh is loaded, and checked by load_mesh, before.)
#include <cmath>

#include <fmt/format.h>

#include "docksim/random.h"
#include "docksim/scenario.h"
#include "io/yaml_reader.h"
#include "scenario/scenario_internal.h"

namespace docksim {

namespace {

// Deterministic samples of the spawn region (body origin in S): corners and a grid.
std::vector<Vec3> spawn_samples(const SpawnDef& sp, Mode mode) {
  std::vector<Vec3> out;
  const std::vector<double> depths = mode == Mode::kSixDof ? std::vector<double>{sp.depth_min, sp.depth_max}
                                                           : std::vector<double>{0.0};
  constexpr int kN = 9;
  for (double z : depths) {
    switch (sp.type) {
      case SpawnType::kFixed: out.push_back(sp.position_S); break;
      case SpawnType::kBand:
        for (int sx : {-1, 1})
          for (int sy : {-1, 1})
            for (int i = 0; i < kN; ++i)
              for (int j = 0; j < kN; ++j) {
                const double a = sp.band_min + (sp.band_max - sp.band_min) * i / (kN - 1);
                const double b = sp.band_min + (sp.band_max - sp.band_min) * j / (kN - 1);
                out.emplace_back(sx * a, sy * b, z);
              }
        break;
      case SpawnType::kUniformRing:
        for (int i = 0; i < kN; ++i)
          for (int k = 0; k < 72; ++k) {
            const double r = sp.ring_min + (sp.ring_max - sp.ring_min) * i / (kN - 1);
            const double th = 2 * M_PI * k / 72;
            out.emplace_back(r * std::cos(th), r * std::sin(th), z);
          }
        break;
    }
  }
  return out;
}

std::string fmt_vec(const Vec3& v) { return fmt::format("({:.3g}, {:.3g}, {:.3g})", v.x(), v.y(), v.z()); }

}  // namespace

void check_scenario_geometry(ScenarioDef& s, const YamlNode& root) {
  const Mode mode = s.sim.mode;
  const StationFrame frame = station_frame(s.station);

  auto task = root.find("task");
  auto where = [&](const std::string& key) -> YamlNode {
    if (task && task->has(key)) return (*task)[key];
    return task ? *task : root;
  };
  // Workspace.
  const int dims = mode == Mode::kSixDof ? 3 : 2;
  for (int i = 0; i < dims; ++i) {
    if (!std::isfinite(s.task.workspace_max_S(i) - s.task.workspace_min_S(i)) && i == 2)
      where("workspace").fail("6dof needs finite depth bounds (expected workspace.z: [min, max])");
  }
  const TaskDef& t = s.task;
  auto inside_ws = [&](const Vec3& p) {
    for (int i = 0; i < dims; ++i)
      if (p(i) < t.workspace_min_S(i) || p(i) > t.workspace_max_S(i)) return false;
    return true;
  };
  if (!inside_ws(s.station.docking.goal_S))
    where("workspace").fail(fmt::format("the docking goal {} lies outside the workspace", fmt_vec(s.station.docking.goal_S)));

  // Spawns: inside the workspace (body origin and nose, heading at the goal) and clear of the
  // station (the body's bounding sphere, radius half the hull length plus its radius, must not
  // touch the station mesh's bounding box in S).
  const VehicleDef& v = s.vehicle;
  const double reach = 0.5 * v.hull.length + 0.5 * v.hull.diameter + (v.hull.center_B.norm());
  Eigen::AlignedBox3d station_box_S;
  if (s.station_mesh_W)
    for (const auto& p : s.station_mesh_W->vertices) station_box_S.extend(frame.to_station(p));
  std::vector<std::pair<std::string, Eigen::AlignedBox3d>> obstacle_boxes_S;  // colliding map geometry, in S
  if (s.map_collisions) {
    auto add = [&](const std::string& name, const TriangleMesh& m) {
      Eigen::AlignedBox3d b;
      for (const auto& p : m.vertices) b.extend(frame.to_station(p));
      obstacle_boxes_S.emplace_back(name, b);
    };
    for (std::size_t i = 0; i < s.obstacle_meshes_W.size(); ++i)
      add(fmt::format("obstacle map.obstacles[{}]", i), s.obstacle_meshes_W[i]);
    if (s.seabed_mesh_W) add("the seabed", *s.seabed_mesh_W);
  }
  YamlNode spawn_node = where("spawn");
  for (const Vec3& p : spawn_samples(t.spawn, mode)) {
    Vec3 to_goal = s.station.docking.goal_S - p;
    const double yaw = t.spawn.type == SpawnType::kFixed ? t.spawn.yaw : std::atan2(to_goal.y(), to_goal.x());
    const Vec3 nose = p + Vec3(std::cos(yaw) * v.nose_B.x() - std::sin(yaw) * v.nose_B.y(),
                               std::sin(yaw) * v.nose_B.x() + std::cos(yaw) * v.nose_B.y(), v.nose_B.z());
    if (!inside_ws(p) || !inside_ws(nose))
      spawn_node.fail(fmt::format("the spawn region reaches outside the workspace (got a start at {} with its nose at {}, "
                                  "expected inside x [{:g}, {:g}], y [{:g}, {:g}]{})",
                                  fmt_vec(p), fmt_vec(nose), t.workspace_min_S.x(), t.workspace_max_S.x(),
                                  t.workspace_min_S.y(), t.workspace_max_S.y(),
                                  dims == 3 ? fmt::format(", z [{:g}, {:g}]", t.workspace_min_S.z(), t.workspace_max_S.z()) : ""));
    if (!station_box_S.isEmpty()) {
      Vec3 q = p;
      if (mode == Mode::kPlanar) q.z() = std::clamp(0.0, station_box_S.min().z(), station_box_S.max().z());
      const double d = station_box_S.exteriorDistance(q);
      if (d < reach)
        spawn_node.fail(fmt::format("the spawn region overlaps the station (got a start at {}, {:.2f} m from the station's "
                                    "bounds; expected at least {:.2f} m, half the hull length plus its radius)",
                                    fmt_vec(p), d, reach));
    }
    // Obstacles: the real distance (in planar mode the body keeps its start depth).
    Vec3 q = p;
    if (mode == Mode::kPlanar) q.z() = t.spawn.type == SpawnType::kFixed ? p.z() : s.station.docking.goal_S.z();
    for (const auto& [name, box] : obstacle_boxes_S) {
      const double d = box.exteriorDistance(q);
      if (d < reach)
        spawn_node.fail(fmt::format("the spawn region overlaps {} (got a start at {}, {:.2f} m from its bounds; expected "
                                    "at least {:.2f} m, half the hull length plus its radius)",
                                    name, fmt_vec(q), d, reach));
    }
  }

  // A sonar observation needs sensors.
  if (t.observe_sonar && s.sensors.empty())
    where("observe_sonar").fail("observe_sonar is true but no sensors are defined (expected a `sensors` list in the "
                                "scenario or the vehicle file)");
}

}  // namespace docksim

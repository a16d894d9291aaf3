// Reads a scenario's `map:` section (format: scenarios/README.md, "Occupancy map and sonar")
// into the MapSceneDef the occupancy map is built from, and checks it.
#include <cmath>

#include <fmt/format.h>

#include "scenario/scenario_internal.h"
#include "sensing/map_scene_def.h"

namespace docksim {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = INFINITY;
constexpr double kDefaultMargin = 2.0;  // [m] default bounds: the workspace grown by this

std::string vec_text(const Vec3& v) { return fmt::format("[{:g}, {:g}, {:g}]", v.x(), v.y(), v.z()); }

BoxObstacle read_box(const YamlNode& n) {
  n.check_keys({"center", "half_extents", "yaw", "yaw_deg"});
  BoxObstacle b;
  b.center = n["center"].as_vec3();
  b.half_extents = n["half_extents"].as_vec3();
  if ((b.half_extents.array() <= 0.0).any())
    n["half_extents"].fail(fmt::format("out of range (got {}, expected three half extents > 0 [m])", vec_text(b.half_extents)));
  b.yaw = read_angle(n, "yaw", 0.0);
  return b;
}

CylinderObstacle read_cylinder(const YamlNode& n) {
  n.check_keys({"center", "radius", "height"});
  CylinderObstacle c;
  c.center = n["center"].as_vec3();
  c.radius = n["radius"].as_double(0, kInf, true);
  c.height = n["height"].as_double(0, kInf, true);
  return c;
}

// Where each key of the MapSceneDef came from in the file, to report the occupancy map's own
// findings (too many voxels, a seabed outside explicit bounds ...) at the right line.
struct KeyMap {
  std::vector<std::pair<std::string, YamlNode>> keys;  // MapSceneDef key path -> file node
  void add(std::string key, const YamlNode& n) { keys.emplace_back(std::move(key), n); }

  [[noreturn]] void rethrow(const LoadError& e, const YamlNode& fallback) const {
    for (const auto& [key, node] : keys) {
      const std::string& k = e.key_path();
      if (k.compare(0, key.size(), key) == 0 && (k.size() == key.size() || k[key.size()] == '.'))
        throw LoadError(node.where(), node.key_path() + k.substr(key.size()), e.problem());
    }
    throw LoadError(fallback.where(), e.key_path(), e.problem());
  }
};

}  // namespace

void read_map_section(ScenarioDef& s, const YamlNode& root, const fs::path& dir) {
  MapSceneDef& scene = s.map_scene;
  scene = default_map_scene_def();
  scene.key_path = "map";
  s.obstacle_meshes_W.clear();
  KeyMap keys;
  const std::optional<YamlNode> node = root.find("map");
  const YamlNode here = node ? *node : root;
  if (s.station_mesh_W) {  // the station is always in the map
    scene.meshes.push_back(*s.station_mesh_W);
    keys.add("map.meshes[0]", root["station"]["mesh"]);
  }
  double margin = kDefaultMargin;
  std::optional<Eigen::AlignedBox3d> bounds;
  if (node) {
    node->check_keys({"resolution", "bounds", "margin", "seabed", "obstacles", "collisions"});
    if (auto r = node->find("resolution")) {
      scene.resolution = r->as_double(0, kInf, true);
      keys.add("map.resolution", *r);
    }
    if (auto m = node->find("margin")) margin = m->as_double(0, kInf);
    if (auto b = node->find("bounds")) {
      b->check_keys({"min", "max"});
      const Vec3 lo = (*b)["min"].as_vec3(), hi = (*b)["max"].as_vec3();
      if ((lo.array() >= hi.array()).any())
        b->fail(fmt::format("min must be < max on every axis (got min {}, max {})", vec_text(lo), vec_text(hi)));
      if (node->has("margin")) (*node)["margin"].fail("margin grows the default bounds: give bounds or margin, not both");
      bounds = Eigen::AlignedBox3d(lo, hi);
      keys.add("map.bounds", *b);
    }
    if (auto sb = node->find("seabed")) {
      sb->check_keys({"depth", "mesh"});
      if (sb->has("depth") == sb->has("mesh"))
        sb->fail("expected either depth (a flat seabed at z = depth [m]) or mesh (a seabed surface), exactly one");
      if (auto d = sb->find("depth")) {
        scene.seabed_depth = d->as_double();
        keys.add("map.seabed_depth", *d);
      } else {
        const YamlNode m = (*sb)["mesh"];
        scene.seabed_mesh = load_mesh(read_mesh_def(m, dir));  // pose in the world frame
        keys.add("map.seabed_mesh", m);
      }
    }
    if (auto list = node->find("obstacles")) {
      if (!list->is_sequence()) list->fail(fmt::format("expected a list of obstacles (got {})", list->describe_value()));
      for (std::size_t i = 0; i < list->size(); ++i) {
        const YamlNode o = list->at(i);
        if (!o.is_map() || o.size() != 1)
          o.fail("expected one obstacle: {box: {center, half_extents, yaw}}, {cylinder: {center, radius, height}} or "
                 "{mesh: {file, units, scale, y_up, pose}}");
        o.check_keys({"box", "cylinder", "mesh"});
        if (auto b = o.find("box")) {
          keys.add(fmt::format("map.boxes[{}]", scene.boxes.size()), *b);
          scene.boxes.push_back(read_box(*b));
          s.obstacle_meshes_W.push_back(box_mesh(scene.boxes.back()));
        } else if (auto c = o.find("cylinder")) {
          keys.add(fmt::format("map.cylinders[{}]", scene.cylinders.size()), *c);
          scene.cylinders.push_back(read_cylinder(*c));
          s.obstacle_meshes_W.push_back(cylinder_mesh(scene.cylinders.back()));
        } else {
          const YamlNode m = o["mesh"];
          keys.add(fmt::format("map.meshes[{}]", scene.meshes.size()), m);
          scene.meshes.push_back(load_mesh(read_mesh_def(m, dir)));  // pose in the world frame
          s.obstacle_meshes_W.push_back(scene.meshes.back());
        }
      }
    }
    s.map_collisions = node->get_bool("collisions", true);
  }
  scene.bounds = bounds ? *bounds : default_map_bounds(s, margin);
  s.seabed_mesh_W.reset();
  if (scene.seabed_mesh) s.seabed_mesh_W = scene.seabed_mesh;
  if (scene.seabed_depth) {  // a rectangle well beyond the map, for Bullet
    constexpr double kBeyond = 100.0;  // [m]
    const Eigen::Vector3d lo = scene.bounds.min().array() - kBeyond, hi = scene.bounds.max().array() + kBeyond;
    const double z = *scene.seabed_depth;
    TriangleMesh& m = s.seabed_mesh_W.emplace();
    m.vertices = {{lo.x(), lo.y(), z}, {hi.x(), lo.y(), z}, {hi.x(), hi.y(), z}, {lo.x(), hi.y(), z}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}};  // normal -z: up, toward the water
  }
  scene.where = here.where();
  // Checked now when something will use the map; a scenario without sensors or `map` section
  // (whatever its size) loads as before, and `docksim map` reports its problems at build time.
  if (!node && s.sensors.empty()) return;
  try {
    sensing::validate_map_scene_def(scene);
  } catch (const LoadError& e) {
    keys.rethrow(e, here);
  }
}

}  // namespace docksim

// Reads a scenario file (format: scenarios/README.md) and checks it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "docksim/kinematics.h"
#include "docksim/scenario.h"
#include "io/yaml_reader.h"
#include "scenario/scenario_internal.h"
#include "vehicle/sensor_yaml.h"

namespace docksim {

namespace fs = std::filesystem;

double read_angle(const YamlNode& parent, const std::string& key, double fallback) {
  const bool rad = parent.has(key), deg = parent.has(key + "_deg");
  if (rad && deg) parent[key + "_deg"].fail(fmt::format("give either {} [rad] or {}_deg [deg], not both", key, key));
  if (rad) return parent[key].as_double();
  if (deg) return parent[key + "_deg"].as_double() * std::numbers::pi / 180.0;
  return fallback;
}

namespace {

constexpr double kInf = INFINITY;

std::string resolve(const YamlNode& n, const fs::path& base_dir) {
  const std::string rel = n.as_string();
  if (rel.empty()) n.fail("empty path (expected a file name)");
  fs::path p(rel);
  if (p.is_relative()) p = base_dir / p;
  return p.lexically_normal().string();
}

struct Pose {
  Vec3 position = Vec3::Zero();
  double roll = 0, pitch = 0, yaw = 0;
};
Pose read_pose(const YamlNode& n) {
  n.check_keys({"position", "roll", "pitch", "yaw", "roll_deg", "pitch_deg", "yaw_deg"});
  Pose p;
  if (auto pos = n.find("position")) p.position = pos->as_vec3();
  p.roll = read_angle(n, "roll", 0.0);
  p.pitch = read_angle(n, "pitch", 0.0);
  p.yaw = read_angle(n, "yaw", 0.0);
  return p;
}

// [lo, hi] with lo < hi (or lo <= hi when allow_equal).
std::pair<double, double> read_range(const YamlNode& n, double lo_bound, double hi_bound, bool allow_equal = false) {
  std::vector<double> v = n.as_doubles();
  if (v.size() != 2) n.fail(fmt::format("expected [min, max] (got {} numbers)", v.size()));
  if (v[0] < lo_bound || v[1] > hi_bound)
    n.fail(fmt::format("out of range (got [{:g}, {:g}], expected within [{:g}, {:g}])", v[0], v[1], lo_bound, hi_bound));
  if (allow_equal ? v[0] > v[1] : v[0] >= v[1])
    n.fail(fmt::format("min must be {} max (got [{:g}, {:g}])", allow_equal ? "<=" : "<", v[0], v[1]));
  return {v[0], v[1]};
}

// A scale factor: a number (fixed) or [min, max] (uniform per episode), within (0, 10].
std::pair<double, double> read_scale(const YamlNode& n) {
  if (!n.is_sequence()) {
    const double f = n.as_double(0, 10, /*lo_open=*/true);
    return {f, f};
  }
  const auto r = read_range(n, 0, 10, /*allow_equal=*/true);
  if (!(r.first > 0)) n.fail(fmt::format("out of range (got [{:g}, {:g}], expected factors > 0)", r.first, r.second));
  return r;
}

CoefficientsDef read_coefficients(const YamlNode& n) {
  n.check_keys({"added_mass", "damping"});
  CoefficientsDef c;
  if (auto a = n.find("added_mass")) c.added_mass = read_scale(*a);
  if (auto d = n.find("damping")) c.damping = read_scale(*d);
  return c;
}

GaussMarkovDef read_gauss_markov(const YamlNode& n) {
  n.check_keys({"mean", "min", "max", "mu", "noise", "initial"});
  GaussMarkovDef g;
  g.mean = n["mean"].as_double();
  g.min = n.get_double("min", g.mean);
  g.max = n.get_double("max", g.mean);
  g.mu = n.has("mu") ? n["mu"].as_double(0, kInf) : 0.0;
  g.noise = n.has("noise") ? n["noise"].as_double(0, kInf) : 0.0;
  if (!(g.min <= g.mean && g.mean <= g.max))
    n.fail(fmt::format("expected min <= mean <= max (got min {:g}, mean {:g}, max {:g})", g.min, g.mean, g.max));
  if (n.has("initial")) {
    const std::string initial = n["initial"].as_string();
    if (initial == "uniform") g.uniform_initial = true;
    else if (initial != "mean") n["initial"].fail(fmt::format("unknown initial value (got '{}', expected mean or uniform)", initial));
    if (g.uniform_initial && !(g.min < g.max))
      n["initial"].fail(fmt::format("uniform needs min < max (got min {:g}, max {:g})", g.min, g.max));
  }
  return g;
}

CurrentDef read_current(const YamlNode& n) {
  n.check_keys({"type", "velocity", "speed", "horizontal_angle", "vertical_angle"});
  CurrentDef c;
  const std::string type = n["type"].as_string();
  // A key of another type is refused, not ignored (a velocity under type: none did nothing).
  const std::vector<std::pair<std::string, std::vector<std::string>>> keys_of = {
      {"none", {}}, {"constant", {"velocity"}}, {"gauss_markov", {"speed", "horizontal_angle", "vertical_angle"}}};
  for (const auto& [t, keys] : keys_of) {
    if (t != type) continue;
    for (const char* k : {"velocity", "speed", "horizontal_angle", "vertical_angle"})
      if (n.has(k) && std::find(keys.begin(), keys.end(), k) == keys.end())
        n[k].fail(fmt::format("not used by a current of type {} (remove it{})", type,
                              std::string(k) == "velocity" ? ", or use type: constant" : ", or use type: gauss_markov"));
  }
  if (type == "none") {
    c.type = CurrentType::kNone;
  } else if (type == "constant") {
    c.type = CurrentType::kConstant;
    c.velocity_W = n["velocity"].as_vec3();
  } else if (type == "gauss_markov") {
    c.type = CurrentType::kGaussMarkov;
    c.speed = read_gauss_markov(n["speed"]);
    if (c.speed.min < 0) n["speed"]["min"].fail(fmt::format("a speed cannot be negative (got {:g})", c.speed.min));
    c.horizontal_angle = n.has("horizontal_angle") ? read_gauss_markov(n["horizontal_angle"]) : GaussMarkovDef{};
    c.vertical_angle = n.has("vertical_angle") ? read_gauss_markov(n["vertical_angle"]) : GaussMarkovDef{};
  } else {
    n["type"].fail(fmt::format("unknown current type (got '{}', expected none, constant or gauss_markov)", type));
  }
  return c;
}

CaptureVolumeDef read_capture_volume(const YamlNode& n) {
  n.expect_map();
  CaptureVolumeDef c;
  const std::string shape = n["shape"].as_string();
  if (shape == "cylinder") {
    n.check_keys({"shape", "radius", "x_range", "axis"});
    c.shape = CaptureVolumeDef::Shape::kCylinder;
    c.radius = n["radius"].as_double(0, kInf, true);
    std::tie(c.x_min, c.x_max) = read_range(n["x_range"], -kInf, kInf);
    if (auto a = n.find("axis")) {
      const std::vector<double> yz = a->as_doubles();
      if (yz.size() != 2) a->fail(fmt::format("expected [y, z] of the axis in the station frame (got {} numbers)", yz.size()));
      c.axis_yz = Eigen::Vector2d(yz[0], yz[1]);
    }
  } else if (shape == "box") {
    n.check_keys({"shape", "min", "max"});
    c.shape = CaptureVolumeDef::Shape::kBox;
    c.min_S = n["min"].as_vec3();
    c.max_S = n["max"].as_vec3();
    for (int i = 0; i < 3; ++i)
      if (!(c.min_S(i) < c.max_S(i)))
        n["max"].fail(fmt::format("every max must exceed its min (got min {:g} and max {:g} on {})", c.min_S(i),
                                  c.max_S(i), "xyz"[i]));
  } else {
    const std::string hint = closest_match(shape, {"cylinder", "box"});
    n["shape"].fail(fmt::format("unknown capture volume shape (got '{}'{}, expected cylinder or box)", shape,
                                hint.empty() ? "" : ", did you mean '" + hint + "'?"));
  }
  return c;
}

SuccessDef read_success(const YamlNode& n, SuccessDef d) {
  n.expect_map();
  if (auto t = n.find("type")) {
    const std::string type = t->as_string();
    if (type == "capture") d.type = SuccessType::kCapture;
    else if (type == "paper_box") d.type = SuccessType::kPaperBox;
    else {
      const std::string hint = closest_match(type, {"capture", "paper_box"});
      t->fail(fmt::format("unknown success test (got '{}'{}, expected capture or paper_box)", type,
                          hint.empty() ? "" : ", did you mean '" + hint + "'?"));
    }
  }
  if (d.type == SuccessType::kCapture)  // the box's keys would be ignored: refuse them
    for (const char* key : {"x_range", "y_tolerance", "z_tolerance"})
      if (n.has(key))
        n[key].fail(fmt::format("a key of the paper_box test, ignored by the capture test (expected no {} with type "
                                "capture: the capture volume bounds the position)", key));
  if (d.type == SuccessType::kCapture)
    n.check_keys({"type", "yaw_tolerance", "pitch_tolerance", "hold_steps", "max_arrival_speed"});
  else
    n.check_keys({"type", "x_range", "y_tolerance", "z_tolerance", "yaw_tolerance", "pitch_tolerance", "hold_steps",
                  "max_arrival_speed"});
  if (auto x = n.find("x_range")) std::tie(d.x_min, d.x_max) = read_range(*x, -kInf, 0.0);
  if (auto x = n.find("y_tolerance")) d.y_tolerance = x->as_double(0, kInf, true);
  if (auto x = n.find("z_tolerance")) d.z_tolerance = x->as_double(0, kInf, true);
  if (auto x = n.find("yaw_tolerance")) d.yaw_tolerance = x->as_double(0, std::numbers::pi, true);
  if (auto x = n.find("pitch_tolerance")) d.pitch_tolerance = x->as_double(0, std::numbers::pi / 2, true);
  if (auto x = n.find("hold_steps")) {
    d.hold_steps = x->as_int();
    if (d.hold_steps < 1) x->fail(fmt::format("out of range (got {}, expected >= 1)", d.hold_steps));
  }
  if (auto x = n.find("max_arrival_speed")) d.max_arrival_speed = x->as_double(0, kInf, true);
  return d;
}

// The docking section. The success test's type defaults to capture when a capture volume is
// given, else to paper_box for a station that cannot be collided with (no mesh, or
// collisions: false); a colliding station without a capture volume must say paper_box itself.
DockingDef read_docking(const YamlNode& n, bool colliding_mesh) {
  n.check_keys({"goal", "region", "capture_volume", "success"});
  DockingDef d;
  if (auto g = n.find("goal")) d.goal_S = g->as_vec3();
  if (auto r = n.find("region")) {
    r->check_keys({"length", "half_angle_y", "half_angle_z"});
    const double half_pi = std::numbers::pi / 2;
    if (auto x = r->find("length")) d.region.length = x->as_double(0, kInf, true);
    if (auto x = r->find("half_angle_y")) d.region.half_angle_y = x->as_double(0, half_pi, true, true);
    if (auto x = r->find("half_angle_z")) d.region.half_angle_z = x->as_double(0, half_pi, true, true);
  }
  if (auto c = n.find("capture_volume")) d.capture = read_capture_volume(*c);
  SuccessDef defaults;
  defaults.type = d.capture.defined() ? SuccessType::kCapture : SuccessType::kPaperBox;
  const auto s = n.find("success");
  if (s) d.success = read_success(*s, defaults);
  else d.success = defaults;
  const bool explicit_type = s && s->has("type");
  if (d.success.type == SuccessType::kCapture && !d.capture.defined())
    (*s)["type"].fail("the capture test needs station.docking.capture_volume (expected the free space a docked nose "
                      "is in, e.g. {shape: cylinder, radius, x_range} for a funnel's bore)");
  if (colliding_mesh && !d.capture.defined() && !explicit_type)
    n.fail("a station with collisions needs a capture volume, or the paper's box chosen explicitly (expected "
           "capture_volume: {shape: cylinder, radius: R, x_range: [x0, x1]} for the bore, or success: {type: "
           "paper_box}; see scenarios/README.md)");
  return d;
}

StationDef read_station(const YamlNode& n, const fs::path& dir) {
  n.check_keys({"pose", "mesh", "collisions", "docking"});
  StationDef s;
  if (auto pose = n.find("pose")) {
    Pose p = read_pose(*pose);
    s.position_W = p.position;
    s.roll = p.roll;
    s.pitch = p.pitch;
    s.yaw = p.yaw;
  }
  if (auto m = n.find("mesh")) s.mesh = read_mesh_def(*m, dir);
  s.collisions = n.get_bool("collisions", true);
  const bool colliding_mesh = s.mesh && s.collisions;
  if (auto d = n.find("docking")) {
    s.docking = read_docking(*d, colliding_mesh);
  } else if (colliding_mesh) {
    n.fail("a station with collisions needs station.docking with a capture volume (expected docking: "
           "{capture_volume: {shape: cylinder, radius: R, x_range: [x0, x1]}} for the bore, or success: {type: "
           "paper_box}; see scenarios/README.md)");
  }
  return s;
}

ShapingDef read_shaping(const YamlNode& n) {
  n.check_keys({"type", "weight", "gamma"});
  ShapingDef s;
  const std::string type = n.get_string("type", "docking_axis");
  if (type == "none") return s;
  if (type != "docking_axis") n["type"].fail(fmt::format("unknown shaping (got '{}', expected docking_axis or none)", type));
  s.type = ShapingType::kDockingAxis;
  if (!n.has("weight")) n.fail("docking_axis shaping needs a weight (per radian of the nose's angle off the docking axis, e.g. 100)");
  s.weight = n["weight"].as_double(0, kInf, /*lo_open=*/true);
  if (n.has("gamma")) s.gamma = n["gamma"].as_double(0, 1, /*lo_open=*/true);  // the agent's discount factor
  return s;
}

RewardDef read_reward(const YamlNode& n) {
  n.check_keys({"type", "w_distance_outside", "w_distance_inside", "w_thrust", "w_y", "w_yaw", "w_z", "w_pitch",
                "goal", "violation", "w_distance", "shaping"});
  RewardDef r;
  const std::string type = n.get_string("type", "continuous");
  if (type == "continuous") r.type = RewardType::kContinuous;
  else if (type == "anderlini") r.type = RewardType::kAnderlini;
  else if (type == "distance") r.type = RewardType::kDistance;
  else n["type"].fail(fmt::format("unknown reward (got '{}', expected continuous, anderlini or distance)", type));
  auto nonneg = [&](const char* key, double& field) {
    if (auto x = n.find(key)) field = x->as_double(0, kInf);
  };
  nonneg("w_distance_outside", r.w_distance_outside);
  nonneg("w_distance_inside", r.w_distance_inside);
  nonneg("w_y", r.w_y);
  nonneg("w_yaw", r.w_yaw);
  nonneg("w_z", r.w_z);
  nonneg("w_pitch", r.w_pitch);
  nonneg("w_distance", r.w_distance);
  if (auto x = n.find("w_thrust")) {
    r.w_thrust = x->as_doubles();
    for (std::size_t i = 0; i < r.w_thrust.size(); ++i)
      if (r.w_thrust[i] < 0) x->at(i).fail(fmt::format("out of range (got {:g}, expected >= 0)", r.w_thrust[i]));
  }
  if (auto x = n.find("goal")) r.goal = x->as_double();
  if (auto x = n.find("violation")) r.violation = x->as_double();
  if (auto x = n.find("shaping")) r.shaping = read_shaping(*x);
  return r;
}

SpawnDef read_spawn(const YamlNode& n) {
  n.check_keys({"type", "band", "ring", "position", "yaw", "yaw_deg", "yaw_noise", "depth"});
  SpawnDef s;
  const std::string type = n.get_string("type", "band");
  if (type == "band") {
    s.type = SpawnType::kBand;
    if (auto b = n.find("band")) std::tie(s.band_min, s.band_max) = read_range(*b, 0.0, kInf);
  } else if (type == "uniform_ring") {
    s.type = SpawnType::kUniformRing;
    std::tie(s.ring_min, s.ring_max) = read_range(n["ring"], 0.0, kInf);
  } else if (type == "fixed") {
    s.type = SpawnType::kFixed;
    s.position_S = n["position"].as_vec3();
    s.yaw = read_angle(n, "yaw", 0.0);
  } else {
    n["type"].fail(fmt::format("unknown spawn type (got '{}', expected band, uniform_ring or fixed)", type));
  }
  if (auto x = n.find("yaw_noise")) s.yaw_noise = x->as_double(0, std::numbers::pi);
  if (type == "fixed" && !n.has("yaw_noise")) s.yaw_noise = 0.0;
  if (auto d = n.find("depth")) std::tie(s.depth_min, s.depth_max) = read_range(*d, -kInf, kInf, true);
  return s;
}

TaskDef read_task(const YamlNode& n, const VehicleDef& v) {
  n.check_keys({"actuated", "workspace", "spawn", "terminate_on_collision", "observe_sonar", "reward"});
  TaskDef t;
  if (auto a = n.find("actuated")) {
    if (!a->is_sequence() || a->size() == 0) a->fail("expected a non-empty list of thruster names");
    std::vector<std::string> names;
    for (const auto& th : v.thrusters) names.push_back(th.name);
    for (std::size_t i = 0; i < a->size(); ++i) {
      std::string name = a->at(i).as_string();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string hint = closest_match(name, names);
        a->at(i).fail(fmt::format("unknown thruster (got '{}'{}, expected a thruster of {})", name,
                                  hint.empty() ? "" : ", did you mean '" + hint + "'?", v.source_file));
      }
      if (std::find(t.actuated.begin(), t.actuated.end(), name) != t.actuated.end())
        a->at(i).fail(fmt::format("thruster listed twice (got '{}')", name));
      t.actuated.push_back(name);
    }
  }
  if (auto w = n.find("workspace")) {
    w->check_keys({"x", "y", "z"});
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      if (auto ax = w->find(axes[i])) {
        auto [lo, hi] = read_range(*ax, -kInf, kInf);
        t.workspace_min_S(i) = lo;
        t.workspace_max_S(i) = hi;
      }
    }
  }
  if (auto s = n.find("spawn")) t.spawn = read_spawn(*s);
  t.terminate_on_collision = n.get_bool("terminate_on_collision", false);
  t.observe_sonar = n.get_bool("observe_sonar", false);
  if (auto r = n.find("reward")) t.reward = read_reward(*r);
  return t;
}

}  // namespace

MeshDef read_mesh_def(const YamlNode& n, const fs::path& dir) {
  n.check_keys({"file", "scale", "units", "y_up", "pose"});
  MeshDef m;
  m.path = resolve(n["file"], dir);
  m.scale = n.has("scale") ? n["scale"].as_double(0, kInf, true) : 1.0;
  const std::string units = n.get_string("units", "m");
  auto u = mesh_units_from_string(units);
  if (!u) n["units"].fail(fmt::format("unknown unit (got '{}', expected m, cm or mm)", units));
  m.units = *u;
  m.y_up = n.get_bool("y_up", false);
  if (auto pose = n.find("pose")) {
    Pose p = read_pose(*pose);
    m.position_W = p.position;  // relative to the station frame until mesh_in_world()
    m.roll = p.roll;
    m.pitch = p.pitch;
    m.yaw = p.yaw;
  }
  m.where = n.where();
  m.key_path = n.key_path();
  return m;
}


bool is_scenario_file(const std::string& path) { return YamlNode::load_file(path).has("vehicle"); }

ScenarioDef load_scenario(const std::string& path) { return read_scenario(YamlNode::load_file(path), path); }

ScenarioDef read_scenario(const YamlNode& root, const std::string& path) {
  root.check_keys({"name", "description", "mode", "seed", "time", "water", "current", "vehicle", "coefficients",
                   "station", "task", "outputs", "map", "sensors"});
  const fs::path file = fs::absolute(path).lexically_normal();
  const fs::path dir = file.parent_path();
  ScenarioDef s;
  s.file = file.string();
  s.name = root.get_string("name", file.stem().string());
  s.description = root.get_string("description", "");
  if (auto seed = root.find("seed")) {
    const double v = seed->as_double(0, 9.007199254740992e15);
    if (v != std::floor(v)) seed->fail(fmt::format("expected a non-negative integer (got {})", seed->describe_value()));
    s.seed = static_cast<std::uint64_t>(v);
  }
  const std::string mode = root.get_string("mode", "planar");
  if (mode == "planar") s.sim.mode = Mode::kPlanar;
  else if (mode == "6dof") s.sim.mode = Mode::kSixDof;
  else root["mode"].fail(fmt::format("unknown mode (got '{}', expected planar or 6dof)", mode));

  if (auto t = root.find("time")) {
    t->check_keys({"control_step", "physics_step", "max_steps"});
    if (auto x = t->find("control_step")) s.sim.control_step = x->as_double(0, 3600, true);
    if (auto x = t->find("physics_step")) s.sim.physics_step = x->as_double(0, 1, true);
    if (const std::string why = time_step_problem(s.sim.control_step, s.sim.physics_step); !why.empty())
      (t->find("physics_step") ? (*t)["physics_step"] : (*t)["control_step"]).fail(why);
    if (auto x = t->find("max_steps")) {
      s.task.max_steps = x->as_int();
      if (s.task.max_steps < 1) x->fail(fmt::format("out of range (got {}, expected >= 1)", s.task.max_steps));
    }
    // The work of one episode, in physics steps: warned above kLongEpisodeSubsteps (about a
    // minute of one core in contact, where a substep costs ~5 us), never refused.
    const double per_step = std::round(s.sim.control_step / s.sim.physics_step);
    if (per_step * s.task.max_steps > kLongEpisodeSubsteps)
      s.warnings.push_back(fmt::format("{}: time: an episode can take up to {:.3g} physics steps ({} control steps x {:g}; "
                                       "warned above {:.0e}): minutes of CPU per episode", s.file,
                                       per_step * s.task.max_steps, s.task.max_steps, per_step, kLongEpisodeSubsteps));
  }
  if (auto w = root.find("water")) {
    w->check_keys({"density"});
    if (auto d = w->find("density")) s.sim.water_density = d->as_double(900, 1100);
  }
  if (auto c = root.find("current")) s.current = read_current(*c);

  YamlNode vnode = root["vehicle"];
  s.vehicle_file = resolve(vnode, dir);
  std::error_code ec;  // (a name the file system refuses, e.g. too long, is "not found" too)
  if (!fs::exists(s.vehicle_file, ec))
    vnode.fail(fmt::format("vehicle file not found (got '{}', resolved to {})", vnode.as_string(), s.vehicle_file));
  s.vehicle = load_vehicle(s.vehicle_file, &s.warnings);
  if (auto c = root.find("coefficients")) s.coefficients = read_coefficients(*c);

  if (auto st = root.find("station")) s.station = read_station(*st, dir);
  const int max_steps = s.task.max_steps;
  if (auto t = root.find("task")) s.task = read_task(*t, s.vehicle);
  s.task.max_steps = max_steps;
  if (auto o = root.find("outputs")) {
    o->check_keys({"dir"});
    s.outputs.dir = o->get_string("dir", "");
  }
  if (s.outputs.dir.empty()) s.outputs.dir = "runs/" + s.name;
  // Sensors: the vehicle's, then the scenario's (same name: the scenario's replaces it).
  s.sensors = s.vehicle.sensors;
  if (auto sensors = root.find("sensors")) read_sensors(*sensors, /*uuv=*/false, s.sensors);
  // Station mesh (load_mesh names the file, line and key of every problem), then the map.
  if (s.station.mesh) s.station_mesh_W = load_mesh(mesh_in_world(s.station));
  read_map_section(s, root, dir);
  check_scenario_geometry(s, root);
  check_success_test(s, root);
  return s;
}

std::vector<TriangleMesh> collision_meshes(const ScenarioDef& s) {
  std::vector<TriangleMesh> meshes;
  if (s.station_mesh_W && s.station.collisions) meshes.push_back(*s.station_mesh_W);
  if (s.map_collisions) {
    for (const TriangleMesh& m : s.obstacle_meshes_W) meshes.push_back(m);
    if (s.seabed_mesh_W) meshes.push_back(*s.seabed_mesh_W);
  }
  return meshes;
}

std::shared_ptr<const Model> compile_scenario(const ScenarioDef& s) {
  return compile_model(s.vehicle, s.current, s.sim, s.station, collision_meshes(s));
}

}  // namespace docksim

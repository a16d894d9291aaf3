// Reads range sensor definitions (format: assets/vehicles/README.md, "Sensors").
#include "vehicle/sensor_yaml.h"
#include "vehicle/column_name.h"
#include "docksim/input_limits.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace docksim {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDegree = std::numbers::pi / 180.0;

// `key` [rad] or `key_deg` [deg], not both; the node that gave it in *from.
double read_angle(const YamlNode& n, const std::string& key, double fallback, std::optional<YamlNode>* from = nullptr) {
  const bool rad = n.has(key), deg = n.has(key + "_deg");
  if (rad && deg) n[key + "_deg"].fail(fmt::format("give either {} [rad] or {}_deg [deg], not both", key, key));
  if (from) *from = rad ? n.find(key) : n.find(key + "_deg");
  if (rad) return n[key].as_double();
  if (deg) return n[key + "_deg"].as_double() * kDegree;
  return fallback;
}

SensorDef read_sensor(const YamlNode& n, bool uuv) {
  n.check_keys({"name", "type", "pose", "beams", "fov", "fov_deg", "max_range", "range_noise_std", "update_rate_hz"});
  SensorDef s;
  SonarDef& d = s.sonar;
  if (auto name = n.find("name")) {
    s.name = name->as_string();
    if (!is_column_name(s.name))
      name->fail(fmt::format("a sensor name may hold letters, digits and '_' only (got '{}'): it names observation "
                             "entries and CSV columns", s.name));
  }
  const std::vector<std::string> types = {"multibeam_fan", "forward_looking", "altimeter"};
  const std::string type = n["type"].as_string();
  const auto t = sonar_type_from_string(type);
  if (!t) {
    const std::string hint = closest_match(type, types);
    n["type"].fail(fmt::format("unknown sensor type (got '{}'{}, expected multibeam_fan, forward_looking or altimeter)",
                               type, hint.empty() ? "" : ", did you mean '" + hint + "'?"));
  }
  d.type = *t;
  const bool altimeter = d.type == SonarDef::Type::kAltimeter;

  if (auto pose = n.find("pose")) {
    pose->check_keys({"position", "roll", "pitch", "yaw", "roll_deg", "pitch_deg", "yaw_deg"});
    if (auto p = pose->find("position")) d.position_B = p->as_vec3();
    d.roll = read_angle(*pose, "roll", 0.0);
    d.pitch = read_angle(*pose, "pitch", 0.0);
    d.yaw = read_angle(*pose, "yaw", 0.0);
  }
  if (uuv) {  // z-up body frame: T = diag(1, -1, -1) on vectors, T R T on the mount (pitch, yaw flip)
    d.position_B = Vec3(d.position_B.x(), -d.position_B.y(), -d.position_B.z());
    d.pitch = -d.pitch;
    d.yaw = -d.yaw;
  }

  d.beams = altimeter ? 1 : d.beams;
  if (auto b = n.find("beams")) {
    d.beams = b->as_int();
    if (d.beams < 1 || d.beams > kMaxSonarBeams)
      b->fail(fmt::format("out of range (got {}, expected an integer in [1, {}], the limit)", d.beams, kMaxSonarBeams));
    if (altimeter && d.beams != 1)
      b->fail(fmt::format("an altimeter has exactly 1 beam (got {}, expected 1 or no `beams` key)", d.beams));
  }
  std::optional<YamlNode> fov_node;
  d.fov = read_angle(n, "fov", d.fov, &fov_node);
  if (fov_node && altimeter)
    fov_node->fail("an altimeter has one beam along +z of its mount: a field of view does not apply (remove it)");
  if (fov_node && !(d.fov > 0.0 && d.fov <= kTwoPi * (1.0 + 1e-12)))
    fov_node->fail(fmt::format("field of view out of range (got {:g} rad = {:g} deg, expected (0, 2 pi] rad = (0, 360] deg)",
                               d.fov, d.fov / kDegree));
  if (d.fov > kTwoPi) d.fov = kTwoPi;  // 360 deg converted in floating point
  if (auto x = n.find("max_range")) d.max_range = x->as_double(0, INFINITY, true);
  if (auto x = n.find("range_noise_std")) d.range_noise_std = x->as_double(0, INFINITY);
  if (auto x = n.find("update_rate_hz")) d.update_rate_hz = x->as_double(0, INFINITY, true);
  d.where = n.where();
  d.key_path = n.key_path();
  validate_sonar_def(d);  // everything above is checked already; this keeps the two in step
  return s;
}

}  // namespace

void read_sensors(const YamlNode& list, bool uuv, std::vector<SensorDef>& into) {
  if (!list.is_sequence()) list.fail(fmt::format("expected a list of sensors (got {})", list.describe_value()));
  std::vector<std::string> names_here;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlNode n = list.at(i);
    SensorDef s = read_sensor(n, uuv);
    const bool named = !s.name.empty();
    if (!named) s.name = fmt::format("sonar{}", into.size());
    if (std::find(names_here.begin(), names_here.end(), s.name) != names_here.end())
      (named ? n["name"] : n).fail(fmt::format("sensor name used twice in this list (got '{}'{}, expected unique names)",
                                               s.name, named ? "" : ", the default name of this entry"));
    names_here.push_back(s.name);
    auto same = std::find_if(into.begin(), into.end(), [&](const SensorDef& o) { return o.name == s.name; });
    if (same == into.end()) {
      into.push_back(std::move(s));
    } else if (named) {
      *same = std::move(s);  // a scenario's sensor replaces the vehicle's of the same name
    } else {
      n.fail(fmt::format("the default name '{}' of this sensor is taken by a sensor of the vehicle file (expected a "
                         "`name`: the vehicle's name to replace that sensor, a new one to add this)", s.name));
    }
  }
}

}  // namespace docksim

// Reads assets/vehicles/*.yaml into a VehicleDef. The format is documented in
// assets/vehicles/README.md.
#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "docksim/thrusters.h"
#include "docksim/vehicle.h"
#include "io/yaml_reader.h"
#include "vehicle/column_name.h"
#include "vehicle/sensor_yaml.h"

namespace docksim {

namespace {

// UUV Simulator's body frame is x forward, y port, z up; SNAME's is x forward, y starboard,
// z down. The change of frame is T = diag(1, -1, -1) on vectors, T6 = diag(T, T) on wrenches.
const Vec3 kFluToFrd(1.0, -1.0, -1.0);

Vec3 to_sname(const Vec3& v, bool uuv) { return uuv ? Vec3(v.cwiseProduct(kFluToFrd)) : v; }

Mat6 to_sname(const Mat6& M, bool uuv) {
  if (!uuv) return M;
  Vec6 t;
  t << kFluToFrd, kFluToFrd;
  return t.asDiagonal() * M * t.asDiagonal();
}

// A 6x6 matrix given as 6 numbers (diagonal), 36 numbers (row-major) or 6 lists of 6.
Mat6 read_mat6(const YamlNode& n) {
  if (!n.is_sequence()) n.fail(fmt::format("expected 6 (diagonal) or 36 numbers, or 6 rows of 6 (got {})", n.describe_value()));
  Mat6 M = Mat6::Zero();
  if (n.size() == 6 && n.at(0).is_sequence()) {
    for (std::size_t i = 0; i < 6; ++i) {
      std::vector<double> row = n.at(i).as_doubles();
      if (row.size() != 6) n.at(i).fail(fmt::format("expected a row of 6 numbers (got {})", row.size()));
      for (std::size_t j = 0; j < 6; ++j) M(static_cast<int>(i), static_cast<int>(j)) = row[j];
    }
    return M;
  }
  std::vector<double> v = n.as_doubles();
  if (v.size() == 6) {
    for (int i = 0; i < 6; ++i) M(i, i) = v[static_cast<std::size_t>(i)];
  } else if (v.size() == 36) {
    for (int i = 0; i < 36; ++i) M(i / 6, i % 6) = v[static_cast<std::size_t>(i)];
  } else {
    n.fail(fmt::format("expected 6 (diagonal) or 36 numbers, or 6 rows of 6 (got {} numbers)", v.size()));
  }
  return M;
}

Mat3 read_inertia(const YamlNode& n, bool uuv) {
  n.check_keys({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
  const double ixx = n["ixx"].as_double(0, INFINITY, true), iyy = n["iyy"].as_double(0, INFINITY, true),
               izz = n["izz"].as_double(0, INFINITY, true);
  double ixy = n.get_double("ixy", 0.0), ixz = n.get_double("ixz", 0.0), iyz = n.get_double("iyz", 0.0);
  if (uuv) {  // T I T with T = diag(1, -1, -1)
    ixy = -ixy;
    ixz = -ixz;
  }
  Mat3 I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  Eigen::SelfAdjointEigenSolver<Mat3> es(I);
  if (es.eigenvalues().minCoeff() <= 0.0)
    n.fail("inertia is not positive definite (expected a physical inertia tensor about the CG)");
  return I;
}

RotorDynamicsDef read_dynamics(const YamlNode& n) {
  n.check_keys({"type", "time_constant", "alpha", "beta"});
  RotorDynamicsDef d;
  const std::string type = n["type"].as_string();
  if (type == "zero_order") {
    d.type = RotorDynamicsType::kZeroOrder;
  } else if (type == "first_order") {
    d.type = RotorDynamicsType::kFirstOrder;
    d.time_constant = n["time_constant"].as_double(0.0, INFINITY, true);
  } else if (type == "yoerger") {
    d.type = RotorDynamicsType::kYoerger;
    d.alpha = n["alpha"].as_double(0.0, INFINITY, true);
    d.beta = n["beta"].as_double(0.0, INFINITY);
  } else {
    n["type"].fail(fmt::format("unknown rotor dynamics (got '{}', expected zero_order, first_order or yoerger)", type));
  }
  return d;
}

ThrusterDef read_thruster(const YamlNode& n, bool uuv) {
  n.check_keys({"name", "position", "direction", "max_rpm", "thrust_coefficient", "max_thrust", "dynamics"});
  ThrusterDef t;
  t.name = n["name"].as_string();
  if (!is_column_name(t.name))
    n["name"].fail(fmt::format("a thruster name may hold letters, digits and '_' only (got '{}'): it names CSV columns "
                               "(rpm_<name>, cmd_<name>) and task.actuated entries", t.name));
  t.position_B = to_sname(n["position"].as_vec3(), uuv);
  Vec3 d = to_sname(n["direction"].as_vec3(), uuv);
  if (d.norm() < 1e-9) n["direction"].fail("direction is the zero vector (expected a unit vector)");
  t.direction_B = d.normalized();
  t.max_rpm = n["max_rpm"].as_double(0.0, INFINITY, true);
  t.thrust_coefficient = n["thrust_coefficient"].as_double(0.0, INFINITY, true);
  t.max_thrust = n["max_thrust"].as_double(0.0, INFINITY, true);
  if (auto dyn = n.find("dynamics")) t.dynamics = read_dynamics(*dyn);
  return t;
}

// In docksim's convention damping is dissipative: a negative diagonal entry is almost always a
// UUV Simulator list read without `convention: uuv`.
void check_damping_signs(const YamlNode& n, const Mat6& D) {
  for (int i = 0; i < 6; ++i) {
    if (D(i, i) < 0.0)
      n.fail(fmt::format("negative diagonal damping (got {:g} at index {}, expected >= 0); UUV Simulator "
                         "files list damping with negative signs: add `convention: uuv`", D(i, i), i));
  }
}

// With the signed forward-speed term (UUV Simulator), D_ii(u) = D_l,ii + u D_u,ii can turn
// negative when reversing, and the surge damping force can stay below full reverse thrust at
// every speed, so the vehicle accelerates backwards without bound. Both are warned about.
void warn_signed_damping(const VehicleDef& v, std::vector<std::string>* warnings) {
  if (!warnings || v.damping.forward_speed_term != ForwardSpeedTerm::kSigned) return;
  double thrust_x = 0.0;  // full surge thrust, forward or reverse [N]
  for (const auto& t : v.thrusters)
    thrust_x += peak_thrust(t) * std::fabs(t.direction_B.x());
  const double u_fwd = steady_surge_speed(v, thrust_x);
  const double u_top = std::isfinite(u_fwd) ? std::max(u_fwd, 0.5) : 3.0;
  const char* hint = "; set `forward_speed_term: absolute` to damp reverse motion like forward motion";
  static const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  std::string negative;  // DOFs whose damping turns negative, with the speed where it does
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k <= 300; ++k) {
      const double u = -1.5 * u_top * k / 300.0;
      const double d = v.damping.linear(i, i) + u * v.damping.forward_speed(i, i) +
                       (i == 0 ? v.damping.quadratic(0, 0) * std::fabs(u) : 0.0);
      if (d < 0.0) {
        negative += fmt::format("{}{} (below u = {:.2f} m/s)", negative.empty() ? "" : ", ", kDof[i], u);
        break;
      }
    }
  }
  if (!negative.empty())
    warnings->push_back(fmt::format("{}: with forward_speed_term 'signed' (UUV Simulator semantics) the damping "
                                    "turns negative within 1.5x the top speed {:.2f} m/s in: {}{}",
                                    v.source_file, u_top, negative, hint));
  double max_resist = 0.0, at_u = 0.0;  // largest surge damping force while reversing [N]
  for (int k = 1; k <= 2000; ++k) {
    const double u = -10.0 * u_top * k / 2000.0;
    const double f = -(v.damping.linear(0, 0) + u * v.damping.forward_speed(0, 0) +
                       v.damping.quadratic(0, 0) * std::fabs(u)) * u;
    if (f > max_resist) { max_resist = f; at_u = u; }
  }
  if (thrust_x > 0.0 && max_resist < thrust_x)
    warnings->push_back(fmt::format("{}: with forward_speed_term 'signed' the surge damping never balances full "
                                    "reverse thrust ({:.2f} N; the largest reverse damping force is {:.2f} N at "
                                    "u = {:.2f} m/s): the vehicle runs away in reverse{}",
                                    v.source_file, thrust_x, max_resist, at_u, hint));
}

}  // namespace

VehicleDef load_vehicle(const std::string& path, std::vector<std::string>* warnings) {
  YamlNode root = YamlNode::load_file(path);
  root.check_keys({"name", "description", "convention", "mass", "inertia", "center_of_gravity",
                   "center_of_buoyancy", "volume", "neutrally_buoyant", "added_mass", "linear_damping",
                   "forward_speed_damping", "forward_speed_term", "quadratic_damping", "thrusters",
                   "hull", "nose", "sensors"});
  VehicleDef v;
  v.source_file = path;
  v.name = root.get_string("name", "vehicle");
  const std::string convention = root.get_string("convention", "docksim");
  if (convention != "docksim" && convention != "uuv")
    root["convention"].fail(fmt::format("unknown convention (got '{}', expected docksim or uuv)", convention));
  const bool uuv = convention == "uuv";

  v.mass = root["mass"].as_double(0.0, INFINITY, true);
  v.inertia_G = read_inertia(root["inertia"], uuv);
  v.r_BoG_B = to_sname(root["center_of_gravity"].as_vec3(), uuv);
  v.r_BoB_B = to_sname(root["center_of_buoyancy"].as_vec3(), uuv);
  v.volume = root["volume"].as_double(0.0, INFINITY);
  v.neutrally_buoyant = root.get_bool("neutrally_buoyant", false);
  if (v.volume == 0.0 && !v.neutrally_buoyant)
    root["volume"].fail("volume is 0 and the vehicle is not neutrally_buoyant (expected volume > 0)");

  v.added_mass = to_sname(read_mat6(root["added_mass"]), uuv);
  const double sign = uuv ? -1.0 : 1.0;  // UUV lists damping as negative numbers
  auto read_damping = [&](const char* key, bool required) -> Mat6 {
    if (!required && !root.has(key)) return Mat6::Zero();
    Mat6 D = sign * to_sname(read_mat6(root[key]), uuv);
    check_damping_signs(root[key], D);
    return D;
  };
  v.damping.linear = read_damping("linear_damping", true);
  v.damping.forward_speed = read_damping("forward_speed_damping", false);
  v.damping.quadratic = read_damping("quadratic_damping", true);
  const std::string term = root.get_string("forward_speed_term", "signed");
  if (term == "signed") v.damping.forward_speed_term = ForwardSpeedTerm::kSigned;
  else if (term == "absolute") v.damping.forward_speed_term = ForwardSpeedTerm::kAbsolute;
  else root["forward_speed_term"].fail(fmt::format("unknown value (got '{}', expected signed or absolute)", term));

  // The total mass matrix must be invertible and positive definite.
  const Mat6 M = rigid_body_mass(v) + v.added_mass;
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (M + M.transpose()));
  if (es.eigenvalues().minCoeff() <= 0.0)
    root["added_mass"].fail("M_RB + M_A is not positive definite (expected a physical added-mass matrix)");
  if (warnings && (v.added_mass - v.added_mass.transpose()).norm() > 1e-9 * (1.0 + v.added_mass.norm()))
    warnings->push_back(path + ": added_mass is not symmetric; C_A uses its blocks as given");

  YamlNode th = root["thrusters"];
  if (!th.is_sequence() || th.size() == 0) th.fail("expected a non-empty list of thrusters");
  for (std::size_t i = 0; i < th.size(); ++i) {
    v.thrusters.push_back(read_thruster(th.at(i), uuv));
    for (std::size_t j = 0; j < i; ++j)
      if (v.thrusters[j].name == v.thrusters[i].name)
        th.at(i)["name"].fail(fmt::format("duplicate thruster name (got '{}', expected unique names)", v.thrusters[i].name));
  }

  if (auto hull = root.find("hull")) {
    hull->check_keys({"length", "diameter", "center"});
    v.hull.length = (*hull)["length"].as_double(0.0, INFINITY, true);
    v.hull.diameter = (*hull)["diameter"].as_double(0.0, INFINITY, true);
    if (v.hull.diameter > v.hull.length) (*hull)["diameter"].fail(fmt::format("diameter exceeds length (got {:g} > {:g})", v.hull.diameter, v.hull.length));
    if (auto c = hull->find("center")) v.hull.center_B = to_sname(c->as_vec3(), uuv);
  } else {
    root["hull"].fail("required key is missing");
  }
  v.nose_B = root.has("nose") ? to_sname(root["nose"].as_vec3(), uuv)
                              : Vec3(v.hull.center_B + Vec3(0.5 * v.hull.length, 0, 0));
  if (auto sensors = root.find("sensors")) read_sensors(*sensors, uuv, v.sensors);
  warn_signed_damping(v, warnings);
  return v;
}

}  // namespace docksim

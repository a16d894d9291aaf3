#include "docksim/sonar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "docksim/kinematics.h"
#include "input_error.h"

namespace docksim {

SonarDef default_sonar_def() { return SonarDef{}; }

const char* to_string(SonarDef::Type type) {
  switch (type) {
    case SonarDef::Type::kMultibeamFan: return "multibeam_fan";
    case SonarDef::Type::kForwardLooking: return "forward_looking";
    case SonarDef::Type::kAltimeter: return "altimeter";
  }
  return "?";
}

std::optional<SonarDef::Type> sonar_type_from_string(const std::string& name) {
  for (SonarDef::Type t : {SonarDef::Type::kMultibeamFan, SonarDef::Type::kForwardLooking,
                           SonarDef::Type::kAltimeter}) {
    if (name == to_string(t)) return t;
  }
  return std::nullopt;
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// fov within this of 2 pi counts as a full circle (2 * M_PI computed in any order passes).
constexpr double kFullCircleTolerance = 1e-9;

}  // namespace

void validate_sonar_def(const SonarDef& def) {
  using sensing::number_text;
  auto fail = [&](const std::string& key, const std::string& problem) {
    sensing::throw_input_error(def.where, def.key_path + "." + key, problem);
  };
  auto positive = [&](const char* key, double x) {
    if (!std::isfinite(x) || x <= 0.0) fail(key, "must be finite and > 0 (got " + number_text(x) + ")");
  };
  if (!def.position_B.allFinite()) fail("position_B", "must be finite");
  if (!std::isfinite(def.roll)) fail("roll", "must be finite (got " + number_text(def.roll) + ")");
  if (!std::isfinite(def.pitch)) fail("pitch", "must be finite (got " + number_text(def.pitch) + ")");
  if (!std::isfinite(def.yaw)) fail("yaw", "must be finite (got " + number_text(def.yaw) + ")");
  if (def.beams <= 0) fail("beams", "must be > 0 (got " + std::to_string(def.beams) + ")");
  if (def.type == SonarDef::Type::kAltimeter && def.beams != 1) {
    fail("beams", "an altimeter has exactly 1 beam (got " + std::to_string(def.beams) + ")");
  }
  if (def.type != SonarDef::Type::kAltimeter &&
      (!std::isfinite(def.fov) || def.fov <= 0.0 || def.fov > kTwoPi + kFullCircleTolerance)) {
    char degrees[32];
    std::snprintf(degrees, sizeof degrees, "%.4g", def.fov * 180.0 / std::numbers::pi);
    fail("fov", "must be in (0, 2 pi] rad (got " + number_text(def.fov) + " rad = " + degrees + " deg)");
  }
  positive("max_range", def.max_range);
  if (!std::isfinite(def.range_noise_std) || def.range_noise_std < 0.0) {
    fail("range_noise_std", "must be finite and >= 0 (got " + number_text(def.range_noise_std) + ")");
  }
  positive("update_rate_hz", def.update_rate_hz);
}

namespace {

// Fan angle of beam i: evenly over [-fov/2, fov/2], ends included; a full circle from -pi.
double fan_angle(const SonarDef& def, int i) {
  if (def.beams == 1) return 0.0;
  if (def.fov >= kTwoPi - kFullCircleTolerance) return -std::numbers::pi + kTwoPi * i / def.beams;
  return -0.5 * def.fov + def.fov * i / (def.beams - 1);
}

}  // namespace

SonarBeams sonar_beams(const SonarDef& def) {
  validate_sonar_def(def);
  const Eigen::Matrix3d R_BS = quat_from_euler(def.roll, def.pitch, def.yaw).toRotationMatrix();
  SonarBeams out;
  out.angles.resize(static_cast<std::size_t>(def.beams));
  out.directions_B.resize(static_cast<std::size_t>(def.beams));
  for (int i = 0; i < def.beams; ++i) {
    Eigen::Vector3d d_S;
    double angle = 0.0;
    switch (def.type) {
      case SonarDef::Type::kMultibeamFan:
        angle = fan_angle(def, i);
        d_S = {std::cos(angle), std::sin(angle), 0.0};
        break;
      case SonarDef::Type::kForwardLooking:
        angle = fan_angle(def, i);
        d_S = {std::cos(angle), 0.0, std::sin(angle)};
        break;
      case SonarDef::Type::kAltimeter:
        d_S = Eigen::Vector3d::UnitZ();
        break;
    }
    out.angles[static_cast<std::size_t>(i)] = angle;
    out.directions_B[static_cast<std::size_t>(i)] = (R_BS * d_S).normalized();
  }
  return out;
}

Sonar::Sonar(SonarDef def, const OccupancyMap& map) : def_(std::move(def)), map_(map) {
  SonarBeams beams = sonar_beams(def_);
  angles_ = std::move(beams.angles);
  directions_B_ = std::move(beams.directions_B);
}

Eigen::Vector3d Sonar::origin_W(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB) const {
  return p_W + q_WB * def_.position_B;
}

void Sonar::scan_noiseless(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB,
                           std::span<double> ranges) const {
  DOCKSIM_DEMAND(ranges.size() == directions_B_.size());
  const Eigen::Matrix3d R_WB = q_WB.normalized().toRotationMatrix();
  const Eigen::Vector3d o_W = p_W + R_WB * def_.position_B;
  for (std::size_t i = 0; i < directions_B_.size(); ++i) {
    const Eigen::Vector3d d_W = (R_WB * directions_B_[i]).normalized();
    ranges[i] = map_.cast_ray(o_W, d_W, def_.max_range);
  }
}

void Sonar::scan(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB, Rng& rng,
                 std::span<double> ranges) const {
  scan_noiseless(p_W, q_WB, ranges);
  for (double& range : ranges) {
    const double noise = def_.range_noise_std * standard_normal(rng);  // drawn for every beam
    if (range < def_.max_range) range = std::clamp(range + noise, 0.0, def_.max_range);
  }
}

void Sonar::normalised(std::span<const double> ranges, std::span<double> out) const {
  DOCKSIM_DEMAND(ranges.size() == out.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) out[i] = std::clamp(ranges[i] / def_.max_range, 0.0, 1.0);
}

}  // namespace docksim

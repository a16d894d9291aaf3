#include "docksim/reward.h"

#include <algorithm>
#include <cmath>

#include "docksim/error.h"
#include "docksim/kinematics.h"

namespace docksim {

const char* to_string(RewardType t) {
  switch (t) {
    case RewardType::kContinuous: return "continuous";
    case RewardType::kAnderlini: return "anderlini";
    case RewardType::kDistance: return "distance";
  }
  return "?";
}

const char* to_string(ShapingType t) {
  switch (t) {
    case ShapingType::kNone: return "none";
    case ShapingType::kDockingAxis: return "docking_axis";
  }
  return "?";
}

double shaping_potential(const ShapingDef& def, const Vec3& r, Mode mode) {
  if (def.type == ShapingType::kNone) return 0.0;
  const double rho = mode == Mode::kSixDof ? std::hypot(r.y(), r.z()) : std::fabs(r.y());
  return -def.weight * std::atan2(rho, -r.x());
}

double shaping_reward(const ShapingDef& def, double phi, double phi_next, bool terminal) {
  if (def.type == ShapingType::kNone) return 0.0;
  return def.gamma * (terminal ? 0.0 : phi_next) - phi;
}

namespace {

std::vector<std::string> base_term_names(const RewardDef& def, Mode mode) {
  switch (def.type) {
    case RewardType::kContinuous:
      if (mode == Mode::kSixDof) return {"r_distance", "r_thrust", "r_align_y", "r_align_yaw", "r_align_z", "r_align_pitch", "r_goal", "r_violation"};
      return {"r_distance", "r_thrust", "r_align_y", "r_align_yaw", "r_goal", "r_violation"};
    case RewardType::kAnderlini:
      return {"r_pose", "r_speed", "r_thrust", "r_docked", "r_violation"};
    case RewardType::kDistance:
      return {"r_distance", "r_goal", "r_violation"};
  }
  return {};
}

double distance(const RewardInputs& in) {
  const Vec3& r = in.nose_rel_S;
  return in.mode == Mode::kSixDof ? r.norm() : std::hypot(r.x(), r.y());
}

// Writes the term values in reward_term_names() order (the shaping term, if any, follows them)
// and returns their sum.
double finish(std::vector<RewardTerm>& terms, std::initializer_list<double> values) {
  DOCKSIM_DEMAND(terms.size() >= values.size());
  double sum = 0.0;
  std::size_t i = 0;
  for (double v : values) {
    terms[i++].value = v;
    sum += v;
  }
  return sum;
}


double base_reward(const RewardDef& def, const RewardInputs& in, std::vector<RewardTerm>& terms) {
  const Vec3& r = in.nose_rel_S;
  const bool six = in.mode == Mode::kSixDof;
  const double yaw = wrap_angle(in.yaw);
  switch (def.type) {
    case RewardType::kContinuous: {
      if (in.left_workspace)
        return six ? finish(terms, {0, 0, 0, 0, 0, 0, 0, def.violation}) : finish(terms, {0, 0, 0, 0, 0, def.violation});
      const double wd = in.inside_region ? def.w_distance_inside : def.w_distance_outside;
      double thrust = 0.0;
      for (std::size_t i = 0; i < in.n_norm.size(); ++i)
        thrust -= (i < def.w_thrust.size() ? def.w_thrust[i] : def.w_thrust.back()) * std::fabs(in.n_norm[i]);
      const double ay = in.inside_region ? -def.w_y * std::fabs(r.y()) : 0.0;
      const double ayaw = in.inside_region ? -def.w_yaw * std::fabs(yaw) : 0.0;
      const double goal = in.success ? def.goal : 0.0;
      if (six) {
        const double az = in.inside_region ? -def.w_z * std::fabs(r.z()) : 0.0;
        const double ap = in.inside_region ? -def.w_pitch * std::fabs(in.pitch) : 0.0;
        return finish(terms, {-wd * distance(in), thrust, ay, ayaw, az, ap, goal, 0.0});
      }
      return finish(terms, {-wd * distance(in), thrust, ay, ayaw, goal, 0.0});
    }
    case RewardType::kAnderlini: {
      if (in.left_workspace) return finish(terms, {0, 0, 0, 0, -20000.0});
      const double z = six ? r.z() : 0.0, th = six ? in.pitch : 0.0;
      const double pose = -(0.4 * r.x() * r.x() + 1.2 * r.y() * r.y() + 1.2 * z * z + 0.2 * th * th + 0.4 * yaw * yaw);
      const double speed = -0.5 * in.nu.head<3>().norm() / std::max(r.x() * r.x() + r.y() * r.y() + z * z, 0.05);
      double thrust = 0.0;
      for (double T : in.thrust) thrust -= 0.05 * T * T;
      double docked = 0.0;
      if (in.success) {
        const double eu = in.nu(0) - 0.5;
        auto inv = [](double x, double c) { return c / std::max(x * x, 0.01); };
        docked = 10000.0 + inv(eu, 10000) + inv(in.nu(1), 1000) + inv(in.nu(2), 1000) + inv(in.nu(4), 500) + inv(in.nu(5), 500);
      }
      return finish(terms, {pose, speed, thrust, docked, 0.0});
    }
    case RewardType::kDistance: {
      if (in.left_workspace) return finish(terms, {0, 0, def.violation});
      return finish(terms, {-def.w_distance * distance(in), in.success ? def.goal : 0.0, 0.0});
    }
  }
  return 0.0;
}

}  // namespace

std::vector<std::string> reward_term_names(const RewardDef& def, Mode mode) {
  std::vector<std::string> names = base_term_names(def, mode);
  if (def.shaping.type != ShapingType::kNone) names.push_back("r_shaping");
  return names;
}

std::vector<RewardTerm> reward_terms(const RewardDef& def, Mode mode) {
  std::vector<RewardTerm> terms;
  for (auto& n : reward_term_names(def, mode)) terms.push_back({n, 0.0});
  return terms;
}

double reward(const RewardDef& def, const RewardInputs& in, std::vector<RewardTerm>& terms) {
  const double base = base_reward(def, in, terms);
  if (def.shaping.type == ShapingType::kNone) return base;
  DOCKSIM_DEMAND(!terms.empty() && terms.back().name == "r_shaping");
  terms.back().value = in.shaping;
  return base + in.shaping;
}

}  // namespace docksim

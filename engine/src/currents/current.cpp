#include "docksim/current.h"

#include <algorithm>
#include <cmath>

namespace docksim {

CurrentState current_initial(const CurrentDef& def, std::uint64_t seed) {
  CurrentState s;
  s.rng.seed(derive_seed(seed, SeedStream::kCurrent));
  auto start = [&](const GaussMarkovDef& g) { return g.uniform_initial ? uniform(s.rng, g.min, g.max) : g.mean; };
  if (def.type == CurrentType::kGaussMarkov) {
    s.speed = start(def.speed);
    s.horizontal_angle = start(def.horizontal_angle);
    s.vertical_angle = start(def.vertical_angle);
  } else {
    s.speed = def.speed.mean;
    s.horizontal_angle = def.horizontal_angle.mean;
    s.vertical_angle = def.vertical_angle.mean;
  }
  return s;
}

double gauss_markov_step(const GaussMarkovDef& g, double x, double dt, double standard_normal) {
  double next;
  if (g.mu > 0.0) {
    const double decay = std::exp(-g.mu * dt);
    const double sd = g.noise * std::sqrt((1.0 - decay * decay) / (2.0 * g.mu));
    next = g.mean + (x - g.mean) * decay + sd * standard_normal;
  } else {
    next = x + g.noise * std::sqrt(dt) * standard_normal;  // mu = 0: Brownian motion
  }
  return std::clamp(next, g.min, g.max);
}

void current_advance(const CurrentDef& def, CurrentState& s, double dt) {
  if (def.type != CurrentType::kGaussMarkov) return;
  // Fixed draw order: speed, horizontal, vertical (one normal each, every step).
  const double z1 = standard_normal(s.rng), z2 = standard_normal(s.rng), z3 = standard_normal(s.rng);
  s.speed = gauss_markov_step(def.speed, s.speed, dt, z1);
  s.horizontal_angle = gauss_markov_step(def.horizontal_angle, s.horizontal_angle, dt, z2);
  s.vertical_angle = gauss_markov_step(def.vertical_angle, s.vertical_angle, dt, z3);
}

Vec3 current_velocity_W(const CurrentDef& def, const CurrentState& s) {
  switch (def.type) {
    case CurrentType::kNone: return Vec3::Zero();
    case CurrentType::kConstant: return def.velocity_W;
    case CurrentType::kGaussMarkov: {
      const double ca = std::cos(s.horizontal_angle), sa = std::sin(s.horizontal_angle);
      const double cb = std::cos(s.vertical_angle), sb = std::sin(s.vertical_angle);
      return s.speed * Vec3(ca * cb, sa * cb, sb);
    }
  }
  return Vec3::Zero();
}

}  // namespace docksim

// docksim — water currents (world frame, NED).
//   none:         v_c = 0
//   constant:     v_c = velocity_W
//   gauss_markov: speed s, horizontal angle a (from north towards east) and vertical angle b
//                 (positive down) each follow an Ornstein-Uhlenbeck process
//                   dx = -mu (x - mean) dt + noise dW,   x clamped to [min, max]
//                 integrated exactly over each step dt:
//                   x <- mean + (x - mean) e^{-mu dt} + noise sqrt((1 - e^{-2 mu dt}) / (2 mu)) N(0,1)
//                 so the stationary variance noise^2 / (2 mu) does not depend on dt. (UUV
//                 Simulator's `noise` is a per-update amplitude; docksim's is per sqrt(second).)
//                 v_c = s [cos a cos b, sin a cos b, sin b]
//                 Each channel starts at its mean, or (initial: uniform) at a value drawn
//                 uniformly from [min, max] at every episode's start — with mu = noise = 0 a
//                 random constant current per episode (domain randomisation of the current).
#pragma once

#include <cstdint>
#include "docksim/random.h"

#include "docksim/types.h"

namespace docksim {

enum class CurrentType { kNone, kConstant, kGaussMarkov };

// One Ornstein-Uhlenbeck channel, UUV Simulator's parameter names.
struct GaussMarkovDef {
  double mean = 0.0;   // long-run mean (also the initial value) [m/s or rad]
  double min = 0.0;    // clamp [same unit]
  double max = 0.0;    // clamp
  double mu = 0.0;     // mean-reversion rate [1/s] (>= 0; 0 gives a clamped random walk)
  double noise = 0.0;  // diffusion [unit / sqrt(s)] (>= 0)
  bool uniform_initial = false;  // start uniform in [min, max] instead of at the mean
};

struct CurrentDef {
  CurrentType type = CurrentType::kNone;
  Vec3 velocity_W = Vec3::Zero();     // constant current [m/s]
  GaussMarkovDef speed;               // [m/s]
  GaussMarkovDef horizontal_angle;    // [rad]
  GaussMarkovDef vertical_angle;      // [rad]
};

// Current process state: the three channels and its own RNG stream.
struct CurrentState {
  double speed = 0.0, horizontal_angle = 0.0, vertical_angle = 0.0;
  Rng rng;
};

// Initial state at the channel means (or uniform in [min, max] for uniform_initial channels, drawn
// in the order speed, horizontal, vertical from the process's RNG), RNG seeded with `seed`.
CurrentState current_initial(const CurrentDef& def, std::uint64_t seed);

// Advances the process by dt [s] (no-op for none/constant).
void current_advance(const CurrentDef& def, CurrentState& s, double dt);

// Current velocity in the world frame [m/s].
Vec3 current_velocity_W(const CurrentDef& def, const CurrentState& s);

// One exact Ornstein-Uhlenbeck step of a channel (exposed for tests).
double gauss_markov_step(const GaussMarkovDef& g, double x, double dt, double standard_normal);

}  // namespace docksim

// docksim — running episodes of a controller in an environment, and what they leave behind.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "docksim/agents/controller.h"
#include "docksim/env.h"

namespace docksim::agents {

struct EpisodeRecord {
  int run = 0;                // the protocol's run (docksim eval's paper protocol: 0, 1; else 0)
  int index = 0;              // the episode within its run
  bool success = false;
  EndReason reason = EndReason::kNone;
  int steps = 0;
  double time = 0.0;          // [s] simulated
  double ret = 0.0;           // sum of rewards
  ContactQuality contact;     // contacts (contact_quality.h)
  double thrust_impulse = 0.0;  // [N s] sum |thrust| dt over thrusters (state.h)
  double thrust_energy = 0.0;   // [J] work of the thrusts through the water (state.h)
  double final_distance = 0.0;
  Vec3 start_nose = Vec3::Zero();   // [m] nose relative to the goal, station frame, at the start
  Vec3 final_nose = Vec3::Zero();   // [m] the same at the end
  bool inside_capture = false;      // the nose in the capture volume at the end
  double arrival_speed = 0.0;       // [m/s] nose speed entering the success pose (NaN: not in it)
  CoefficientScale coefficients;    // the episode's scale factors on added mass and damping (scenario `coefficients:`)
};

// Called after reset (step 0, action empty) and after every step with the action applied.
using StepObserver = std::function<void(const DockingEnv&, const StepResult&, std::span<const double> action)>;

// One episode: reset(seed) (or continue the env's RNG when seed is empty), act until
// terminated or truncated.
EpisodeRecord run_episode(DockingEnv& env, Controller& controller, std::optional<std::uint64_t> seed,
                          const StepObserver& observer = {});

struct RunSummary {
  int episodes = 0, docked = 0;
  double success_rate = 0.0;
  double mean_steps_to_goal = 0.0;   // over docked episodes (NaN if none)
  double mean_time_to_goal = 0.0;    // [s] over docked episodes
  double mean_return = 0.0, std_return = 0.0;
  double mean_contacts = 0.0;        // contact onsets per episode
  int total_contacts = 0;
  double mean_contact_time = 0.0;    // [s] per episode
  double max_impulse = 0.0;          // [N s] the largest of all episodes
  double mean_max_impulse = 0.0;     // [N s] mean over episodes of each one's largest
  double mean_first_contact_speed = 0.0;  // [m/s] over episodes with a contact (NaN if none)
  std::array<double, kContactZones> mean_by_zone{};  // onsets per episode, per ContactZone
  double mean_arrival_speed = 0.0;   // [m/s] over docked episodes (NaN if none)
  double mean_thrust_impulse = 0.0;  // [N s] per episode
  double mean_thrust_energy = 0.0;   // [J] per episode
};
RunSummary summarize(const std::vector<EpisodeRecord>& records);

}  // namespace docksim::agents

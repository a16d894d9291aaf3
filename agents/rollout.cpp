#include "docksim/agents/rollout.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace docksim::agents {

EpisodeRecord run_episode(DockingEnv& env, Controller& controller, std::optional<std::uint64_t> seed,
                          const StepObserver& observer) {
  StepResult r = env.reset(seed);
  controller.reset();
  if (observer) observer(env, r, {});
  EpisodeRecord rec;
  rec.start_nose = env.nose_rel_S();
  rec.coefficients = env.state().coefficients;
  while (true) {
    const std::vector<double> a = controller.act(r.obs);
    r = env.step(a);
    rec.ret += r.reward;
    if (observer) observer(env, r, a);
    if (r.terminated || r.truncated) break;
  }
  rec.success = r.info.success;
  rec.reason = r.info.reason;
  rec.steps = r.info.steps;
  rec.time = env.state().t;
  rec.contact = r.info.contact;
  rec.thrust_impulse = r.info.thrust_impulse;
  rec.thrust_energy = r.info.thrust_energy;
  rec.final_distance = r.info.distance;
  rec.final_nose = env.nose_rel_S();
  rec.inside_capture = r.info.inside_capture;
  rec.arrival_speed = r.info.arrival_speed;
  return rec;
}

RunSummary summarize(const std::vector<EpisodeRecord>& records) {
  RunSummary s;
  s.episodes = static_cast<int>(records.size());
  double steps = 0, time = 0, first_speed = 0, arrival = 0;
  int touched = 0;
  for (const auto& r : records) {
    s.mean_return += r.ret;
    s.total_contacts += r.contact.onsets;
    s.mean_contact_time += r.contact.time_s;
    s.max_impulse = std::max(s.max_impulse, r.contact.max_impulse);
    s.mean_max_impulse += r.contact.max_impulse;
    for (std::size_t z = 0; z < s.mean_by_zone.size(); ++z) s.mean_by_zone[z] += r.contact.by_zone[z];
    if (r.contact.onsets > 0) {
      ++touched;
      first_speed += r.contact.first_speed;
    }
    s.mean_thrust_impulse += r.thrust_impulse;
    s.mean_thrust_energy += r.thrust_energy;
    if (r.success) {
      ++s.docked;
      steps += r.steps;
      time += r.time;
      arrival += r.arrival_speed;
    }
  }
  const double n = std::max(1, s.episodes);
  s.success_rate = s.docked / n;
  s.mean_steps_to_goal = s.docked ? steps / s.docked : std::numeric_limits<double>::quiet_NaN();
  s.mean_time_to_goal = s.docked ? time / s.docked : std::numeric_limits<double>::quiet_NaN();
  s.mean_return /= n;
  s.mean_contacts = s.total_contacts / n;
  s.mean_contact_time /= n;
  s.mean_max_impulse /= n;
  for (double& z : s.mean_by_zone) z /= n;
  s.mean_first_contact_speed = touched ? first_speed / touched : std::numeric_limits<double>::quiet_NaN();
  s.mean_arrival_speed = s.docked ? arrival / s.docked : std::numeric_limits<double>::quiet_NaN();
  s.mean_thrust_impulse /= n;
  s.mean_thrust_energy /= n;
  for (const auto& r : records) s.std_return += (r.ret - s.mean_return) * (r.ret - s.mean_return);
  s.std_return = records.size() > 1 ? std::sqrt(s.std_return / (n - 1)) : 0.0;
  return s;
}

}  // namespace docksim::agents

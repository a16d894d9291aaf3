#include "rollout.h"

#include <cmath>
#include <limits>

namespace docksim::agents {

EpisodeRecord run_episode(DockingEnv& env, Controller& controller, std::optional<std::uint64_t> seed,
                          const StepObserver& observer) {
  StepResult r = env.reset(seed);
  controller.reset();
  if (observer) observer(env, r, {});
  EpisodeRecord rec;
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
  rec.contacts = r.info.contacts;
  rec.energy = r.info.energy;
  rec.final_distance = r.info.distance;
  return rec;
}

RunSummary summarize(const std::vector<EpisodeRecord>& records) {
  RunSummary s;
  s.episodes = static_cast<int>(records.size());
  double steps = 0, time = 0;
  for (const auto& r : records) {
    s.mean_return += r.ret;
    s.total_contacts += r.contacts;
    s.mean_energy += r.energy;
    if (r.success) {
      ++s.docked;
      steps += r.steps;
      time += r.time;
    }
  }
  const double n = std::max(1, s.episodes);
  s.success_rate = s.docked / n;
  s.mean_steps_to_goal = s.docked ? steps / s.docked : std::numeric_limits<double>::quiet_NaN();
  s.mean_time_to_goal = s.docked ? time / s.docked : std::numeric_limits<double>::quiet_NaN();
  s.mean_return /= n;
  s.mean_contacts = s.total_contacts / n;
  s.mean_energy /= n;
  for (const auto& r : records) s.std_return += (r.ret - s.mean_return) * (r.ret - s.mean_return);
  s.std_return = records.size() > 1 ? std::sqrt(s.std_return / (n - 1)) : 0.0;
  return s;
}

}  // namespace docksim::agents

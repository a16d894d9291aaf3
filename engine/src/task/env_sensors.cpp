#include "task/env_sensors.h"

#include <algorithm>
#include <cmath>

namespace docksim {

EnvSensors::EnvSensors(const std::vector<Sonar>& sonars) : sonars_(&sonars) {
  for (const Sonar& sonar : sonars) {
    SonarScan& scan = scans_.emplace_back();
    scan.ranges.assign(static_cast<std::size_t>(sonar.beams()), sonar.max_range());
    total_beams_ += static_cast<std::size_t>(sonar.beams());
  }
  last_sample_.assign(sonars.size(), -1);
}

void EnvSensors::reset(std::uint64_t noise_seed) {
  rng_.seed(noise_seed);
  last_sample_.assign(sonars_->size(), -1);
}

void EnvSensors::update(const State& s) {
  for (std::size_t k = 0; k < sonars_->size(); ++k) {
    // t = step * control_step exactly; the 1e-9 keeps a sample due at t from rounding away.
    const auto j = static_cast<std::int64_t>(std::floor(s.t * (*sonars_)[k].def().update_rate_hz + 1e-9));
    if (j <= last_sample_[k]) continue;
    last_sample_[k] = j;
    SonarScan& scan = scans_[k];
    scan.t = s.t;
    scan.p_W = s.body.p_W;
    scan.q_WB = s.body.q_WB;
    (*sonars_)[k].scan(s.body.p_W, s.body.q_WB, rng_, scan.ranges);
  }
}

void EnvSensors::append_normalised(std::vector<float>& obs) const {
  for (std::size_t k = 0; k < sonars_->size(); ++k) {
    const double max_range = (*sonars_)[k].max_range();
    for (double r : scans_[k].ranges) obs.push_back(static_cast<float>(std::clamp(r / max_range, 0.0, 1.0)));
  }
}

}  // namespace docksim

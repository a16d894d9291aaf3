// docksim — the range sensors of one environment: scheduling, noise and the held scans
// (private to the engine; DockingEnv owns one). The sensors themselves are the DockingModel's.
#pragma once

#include <cstdint>
#include <vector>

#include "docksim/env.h"
#include "docksim/sonar.h"

namespace docksim {

class EnvSensors {
 public:
  // The scans of `sonars` (the model's, which must outlive this: DockingEnv holds the model).
  explicit EnvSensors(const std::vector<Sonar>& sonars);

  std::size_t size() const { return sonars_->size(); }
  std::size_t total_beams() const { return total_beams_; }
  const Sonar& sonar(std::size_t k) const { return (*sonars_)[k]; }
  const SonarScan& scan(std::size_t k) const { return scans_[k]; }

  // A new episode: the noise stream is seeded and every sensor is due at once.
  void reset(std::uint64_t noise_seed);
  // Sample-and-hold at s.t: sensor k scans if a sample time j / rate_k (j = 0, 1, ...) has come
  // since its last scan, else it keeps its ranges. Never allocates.
  void update(const State& s);
  // Appends every sensor's normalised ranges (range / max_range in [0, 1]), in order.
  void append_normalised(std::vector<float>& obs) const;

 private:
  const std::vector<Sonar>* sonars_;
  std::vector<SonarScan> scans_;
  std::vector<std::int64_t> last_sample_;  // index j of each sensor's last scan; -1: none yet
  std::size_t total_beams_ = 0;
  Rng rng_;                                // range noise, one stream for all sensors
};

}  // namespace docksim

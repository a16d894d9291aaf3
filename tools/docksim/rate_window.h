// docksim CLI — the rate behind a progress line's ETA: work done per second over a recent window
// of (done, time) samples, counted only from `counting_from` on. Training passes the step at
// which learning starts: TD3's and SAC's random warm-up runs many times faster than the steps
// after it, and counting it would promise an end far too early. A pure function of the samples
// (the caller's clock is for display only), tested in tests/test_rate_window.cpp.
#pragma once

#include <deque>
#include <optional>
#include <utility>

namespace docksim::cli {

class RateWindow {
 public:
  explicit RateWindow(double window_s = 30.0, long counting_from = 0)
      : window_s_(window_s), counting_from_(counting_from) {}

  // A sample: `done` units of work at time t_s [s] (both non-decreasing). Samples before
  // counting_from are left out; the oldest kept sample is the newest one at least window_s
  // before the last, so the rate spans a full window once there is one.
  void add(long done, double t_s) {
    if (done < counting_from_) return;
    samples_.emplace_back(done, t_s);
    while (samples_.size() > 2 && samples_[1].second <= t_s - window_s_) samples_.pop_front();
  }

  // Units per second over the window; nullopt before two samples at different times.
  std::optional<double> rate() const {
    if (samples_.size() < 2) return std::nullopt;
    const auto& [d0, t0] = samples_.front();
    const auto& [d1, t1] = samples_.back();
    if (t1 <= t0) return std::nullopt;
    return static_cast<double>(d1 - d0) / (t1 - t0);
  }

  // Seconds until `total` at the window's rate; nullopt while there is no rate (or it is 0).
  std::optional<double> eta(long total) const {
    const auto r = rate();
    if (!r || *r <= 0.0) return std::nullopt;
    return static_cast<double>(total - samples_.back().first) / *r;
  }

 private:
  double window_s_;
  long counting_from_;
  std::deque<std::pair<long, double>> samples_;
};

}  // namespace docksim::cli

// docksim CLI — a progress line on stderr (redrawn in place on a terminal, printed every 10%
// otherwise): "WHAT DONE/TOTAL  ELAPSED s elapsed, ETA ... s[ (RATE UNIT/s)]  EXTRA". The ETA is
// the remaining work at the rate over the last 30 s (rate_window.h), counted from
// `counting_from` on (training: once learning starts); "-" until there is such a rate.
// Wall-clock time is used for display only.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

#include <fmt/format.h>

#include "rate_window.h"

namespace docksim::cli {

class Progress {
 public:
  // `done_at_start`: the work already done when the line starts (a resumed training's step);
  // `unit`: if given, the window's rate is printed after the ETA ("120 steps/s").
  Progress(std::string what, long total, long counting_from = 0, long done_at_start = 0, std::string unit = "")
      : what_(std::move(what)), unit_(std::move(unit)), total_(total), start_(std::chrono::steady_clock::now()),
        tty_(isatty(2)), window_(30.0, counting_from) {
    window_.add(done_at_start, 0.0);
  }

  void update(long done, const std::string& extra = "") {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    window_.add(done, elapsed);
    const int decile = total_ > 0 ? static_cast<int>(10 * done / total_) : 10;
    if (!tty_ && decile == last_decile_ && done != total_) return;
    last_decile_ = decile;
    const auto eta = window_.eta(total_);
    const auto rate = window_.rate();
    std::string when = eta ? fmt::format("{:.1f} s", *eta) : "-";
    if (!unit_.empty() && rate && *rate > 0) when += fmt::format(" ({:.0f} {}/s)", *rate, unit_);
    std::fprintf(stderr, "%s%s %ld/%ld  %.1f s elapsed, ETA %s  %s%s", tty_ ? "\r\033[K" : "", what_.c_str(), done,
                 total_, elapsed, when.c_str(), extra.c_str(), tty_ ? "" : "\n");
    if (tty_ && done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::string what_, unit_;
  long total_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  int last_decile_ = -1;
  RateWindow window_;
};

}  // namespace docksim::cli

// docksim CLI — a progress line with an ETA on stderr (redrawn in place on a terminal,
// printed every 10% otherwise). Wall-clock time is used for display only.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace docksim::cli {

class Progress {
 public:
  Progress(std::string what, long total)
      : what_(std::move(what)), total_(total), start_(std::chrono::steady_clock::now()), tty_(isatty(2)) {}

  void update(long done, const std::string& extra = "") {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done > 0 ? elapsed * static_cast<double>(total_ - done) / static_cast<double>(done) : 0.0;
    const int decile = total_ > 0 ? static_cast<int>(10 * done / total_) : 10;
    if (!tty_ && decile == last_decile_ && done != total_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s%s %ld/%ld  %.1f s elapsed, ETA %.1f s  %s%s", tty_ ? "\r\033[K" : "", what_.c_str(), done,
                 total_, elapsed, eta, extra.c_str(), tty_ ? "" : "\n");
    if (tty_ && done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::string what_;
  long total_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  int last_decile_ = -1;
};

}  // namespace docksim::cli

// docksim — the stateful part of the success test (station.h): the pose held for hold_steps
// consecutive control steps, and with max_arrival_speed the nose's speed at the first of them
// no faster than that (a run that began too fast never counts; the nose must leave the pose and
// come back slower).
#pragma once

#include <cmath>

#include "docksim/station.h"

namespace docksim {

class SuccessTracker {
 public:
  void reset() {
    held_ = 0;
    arrival_speed_ = NAN;
  }
  // One control step: in_pose from in_success_pose, speed of the nose [m/s]. True: docked.
  bool update(const SuccessDef& d, bool in_pose, double speed);
  int held() const { return held_; }                     // consecutive steps in the pose
  double arrival_speed() const { return arrival_speed_; }  // [m/s] at the first of them (NaN: not in it)

 private:
  int held_ = 0;
  double arrival_speed_ = NAN;
};

}  // namespace docksim

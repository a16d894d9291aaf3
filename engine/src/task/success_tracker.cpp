#include "task/success_tracker.h"

namespace docksim {

bool SuccessTracker::update(const SuccessDef& d, bool in_pose, double speed) {
  if (!in_pose) {
    reset();
    return false;
  }
  if (held_ == 0) arrival_speed_ = speed;
  ++held_;
  return held_ >= d.hold_steps && arrival_speed_ <= d.max_arrival_speed;
}

}  // namespace docksim

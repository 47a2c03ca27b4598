#include "turner/task/completion_time_detector.hpp"

namespace turner::task {

bool CompletionTimeDetector::over_tray(float theta1_rad) const {
  const float limit = parameters_.put_theta1_rad;
  return limit < 0.0f ? theta1_rad < limit : theta1_rad > limit;
}

void CompletionTimeDetector::reset() {
  count_ = 0;
  next_ = 0;
  completion_time_.reset();
  crossing_time_.reset();
}

std::optional<float> CompletionTimeDetector::update(float time_s, float theta1_rad, float tau2_Nm) {
  if (completion_time_) return std::nullopt;
  if (!over_tray(theta1_rad)) {
    // Outside the putting phase nothing counts, and no earlier rise may be walked back into.
    count_ = 0;
    return std::nullopt;
  }
  const float pressing = parameters_.press_sign * tau2_Nm;
  times_[next_] = time_s;
  pressing_[next_] = pressing;
  next_ = (next_ + 1) % kHistory;
  if (count_ < kHistory) ++count_;
  if (pressing <= parameters_.threshold_Nm) return std::nullopt;

  crossing_time_ = time_s;
  // The put's rise starts from the bottom of the basin it climbs out of: walking back from the
  // crossing, the lowest point before the torque rises again by more than the noise margin.
  std::size_t at = (next_ + kHistory - 1) % kHistory;
  std::size_t lowest = at;
  for (std::size_t walked = 1; walked < count_; ++walked) {
    at = (at + kHistory - 1) % kHistory;
    if (pressing_[at] > pressing_[lowest] + parameters_.basin_margin_Nm) break;
    if (pressing_[at] < pressing_[lowest]) lowest = at;
  }
  at = lowest;
  completion_time_ = times_[at];
  return completion_time_;
}

}  // namespace turner::task

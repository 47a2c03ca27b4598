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
  reaction_.reset();
}

std::optional<float> CompletionTimeDetector::update(float time_s, float theta1_rad, float omega2_rad_s, float tau2_Nm) {
  if (completion_time_) return std::nullopt;
  // The lags run on every sample, in the putting phase or not: they carry the arm's motion.
  const float tau2 = reaction_.update(omega2_rad_s, tau2_Nm);
  if (!over_tray(theta1_rad)) {
    // Outside the putting phase nothing counts, and no earlier rise may be walked back into.
    count_ = 0;
    return std::nullopt;
  }
  const float pressing = parameters_.press_sign * tau2;
  times_[next_] = time_s;
  pressing_[next_] = pressing;
  next_ = (next_ + 1) % kHistory;
  if (count_ < kHistory) ++count_;
  if (pressing <= parameters_.threshold_Nm) return std::nullopt;

  crossing_time_ = time_s;
  completion_time_ = onset();
  return completion_time_;
}

float CompletionTimeDetector::slope_at(std::size_t j) const {
  const auto half = static_cast<std::size_t>(parameters_.slope_half_window);
  const std::size_t first = j > half ? j - half : 0;
  const std::size_t last = j + half < count_ ? j + half : count_ - 1;
  const float n = static_cast<float>(last - first + 1);
  float mean_t = 0.0f, mean_p = 0.0f;
  for (std::size_t k = first; k <= last; ++k) {
    mean_t += times_[index(k)];
    mean_p += pressing_[index(k)];
  }
  mean_t /= n;
  mean_p /= n;
  float covariance = 0.0f, variance = 0.0f;
  for (std::size_t k = first; k <= last; ++k) {
    const float dt = times_[index(k)] - mean_t;
    covariance += dt * (pressing_[index(k)] - mean_p);
    variance += dt * dt;
  }
  return variance > 0.0f ? covariance / variance : 0.0f;
}

float CompletionTimeDetector::onset() const {
  std::size_t lowest = 0;
  for (std::size_t j = 1; j < count_; ++j) {
    if (pressing_[index(j)] < pressing_[index(lowest)]) lowest = j;
  }
  for (std::size_t j = lowest; j < count_; ++j) {
    if (slope_at(j) > parameters_.rise_rate_Nm_s) return times_[index(j)];
  }
  // A press too gentle to tell from the drift: the rise began at its lowest point.
  return times_[index(lowest)];
}

}  // namespace turner::task

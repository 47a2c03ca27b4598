#include "turner/sil/servo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "turner/robot/crane_x7.hpp"

namespace turner::sil {

ServoParameters crane_x7_servos() {
  ServoParameters p;
  for (std::size_t i = 0; i < kJointCount; ++i) p.torque_limit[i] = crane_x7::kStallTorque[i];
  return p;
}

PerJoint<float> ServoBank::encoder(const PerJoint<double>& theta) const {
  const double count = 2.0 * std::numbers::pi / parameters_.counts_per_rev;
  PerJoint<float> out{};
  for (std::size_t i = 0; i < kJointCount; ++i) out[i] = static_cast<float>(std::round(theta[i] / count) * count);
  return out;
}

void ServoBank::command(const PerJoint<float>& torque) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const double limit = parameters_.torque_limit[i];
    // A non-finite command is what a corrupted packet would carry: the servo refuses it.
    const double requested = std::isfinite(torque[i]) ? static_cast<double>(torque[i]) : 0.0;
    pending_[i] = std::clamp(requested * parameters_.torque_constant_ratio, -limit, limit);
  }
}

void ServoBank::advance() { applied_ = pending_; }

void ServoBank::reset() {
  pending_ = {};
  applied_ = {};
}

}  // namespace turner::sil

#include "turner/sil/servo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "turner/hal/dynamixel/servo_config.hpp"
#include "turner/robot/crane_x7.hpp"

namespace turner::sil {

ServoParameters crane_x7_servos() {
  ServoParameters p = ideal_servos();
  const hal::dynamixel::ArmServoConfig dxl = hal::dynamixel::crane_x7_servos();
  for (std::size_t i = 0; i < kJointCount; ++i) {
    p.torque_step[i] = static_cast<double>(dxl.joints[i].torque_constant_Nm_per_A) *
                       static_cast<double>(hal::dynamixel::kCurrentUnit_A);
    p.no_load_speed[i] = static_cast<double>(crane_x7::kNoLoadSpeed_rad_s[i]);
  }
  return p;
}

ServoParameters ideal_servos() {
  ServoParameters p;
  for (std::size_t i = 0; i < kJointCount; ++i) p.torque_limit[i] = crane_x7::kStallTorque[i];
  return p;
}

double torque_speed_bound(double torque, double omega, double limit, double no_load_speed) {
  if (no_load_speed <= 0.0) return std::clamp(torque, -limit, limit);
  const double used = omega / no_load_speed;
  return std::clamp(torque, std::max(-limit, -limit * (1.0 + used)), std::min(limit, limit * (1.0 - used)));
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
    double requested = std::isfinite(torque[i]) ? static_cast<double>(torque[i]) : 0.0;
    const double step = parameters_.torque_step[i];
    if (step > 0.0) requested = std::round(requested / step) * step;
    pending_[i] = std::clamp(requested * parameters_.torque_constant_ratio, -limit, limit);
  }
}

void ServoBank::advance() { applied_ = pending_; }

PerJoint<double> ServoBank::applied(const PerJoint<double>& omega) const {
  PerJoint<double> out{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    out[i] = torque_speed_bound(applied_[i], omega[i], parameters_.torque_limit[i], parameters_.no_load_speed[i]);
  }
  return out;
}

void ServoBank::reset() {
  pending_ = {};
  applied_ = {};
}

}  // namespace turner::sil

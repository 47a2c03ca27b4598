#include "turner/hal/dynamixel/servo_config.hpp"

#include "turner/math/scalar.hpp"
#include "turner/robot/crane_x7.hpp"

namespace turner::hal::dynamixel {
namespace {

std::int32_t round_to_int(float v) { return static_cast<std::int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f); }

}  // namespace

ArmServoConfig crane_x7_servos() {
  ArmServoConfig c;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    JointServo& s = c.joints[i];
    s.id = static_cast<std::uint8_t>(2 + i);
    s.model = i == joint(2) ? ServoModel::xm540_w270 : ServoModel::xm430_w350;
    s.torque_constant_Nm_per_A = s.model == ServoModel::xm540_w270 ? 10.6f / 4.4f : 4.1f / 2.3f;
    const float limit = crane_x7::kStallTorque[i] / s.torque_constant_Nm_per_A / kCurrentUnit_A;
    const std::uint16_t max = max_current_limit(s.model);
    s.current_limit = limit >= static_cast<float>(max) ? max : static_cast<std::uint16_t>(limit);
  }
  return c;
}

float angle_from_counts(const JointServo& s, std::int32_t counts) {
  return s.direction * static_cast<float>(counts - kCenterCount) * kRadPerCount;
}

std::int32_t counts_from_angle(const JointServo& s, float theta) {
  return kCenterCount + round_to_int(s.direction * theta / kRadPerCount);
}

float velocity_from_units(const JointServo& s, std::int32_t units) {
  return s.direction * static_cast<float>(units) * kVelocityUnit_rad_s;
}

float torque_from_current_units(const JointServo& s, std::int16_t units) {
  return s.direction * static_cast<float>(units) * kCurrentUnit_A * s.torque_constant_Nm_per_A;
}

std::int16_t current_units_from_torque(const JointServo& s, float tau) {
  if (!math::is_finite(tau)) return 0;
  const float units = s.direction * tau / (s.torque_constant_Nm_per_A * kCurrentUnit_A);
  const auto limit = static_cast<float>(s.current_limit);
  const float clamped = units > limit ? limit : (units < -limit ? -limit : units);
  return static_cast<std::int16_t>(round_to_int(clamped));
}

}  // namespace turner::hal::dynamixel

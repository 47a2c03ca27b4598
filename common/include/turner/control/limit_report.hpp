// Which joints of one arm hit a limit in a control period, one bit per joint (bit n−1 for θ_n).
// The controller only reports; deciding to stop (the firmware's SAFE mode) is the caller's.
#pragma once

#include <cstdint>

#include "turner/control/controller_config.hpp"

namespace turner::control {

struct LimitReport {
  std::uint8_t torque_saturated = 0;  // the commanded torque was clipped to the limit
  std::uint8_t over_velocity = 0;     // |θ̇| above the velocity limit
  std::uint8_t out_of_range = 0;      // θ outside the joint's angle range
  std::uint8_t not_finite = 0;        // a non-finite angle, velocity or torque (motor commanded 0)

  [[nodiscard]] bool faulted() const { return (over_velocity | out_of_range | not_finite) != 0; }
};

// Clips each torque to ±limit, replaces non-finite torques by zero, and reports both; also
// reports velocity and angle faults of the response the torque was computed from.
PerJoint<float> limit_torque(const PerJoint<float>& torque, const PerJoint<float>& theta, const PerJoint<float>& omega,
                             const JointLimits& limits, LimitReport& report);

}  // namespace turner::control

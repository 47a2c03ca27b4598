#include "turner/control/limit_report.hpp"

#include "turner/math/scalar.hpp"

namespace turner::control {

PerJoint<float> limit_torque(const PerJoint<float>& torque, const PerJoint<float>& theta, const PerJoint<float>& omega,
                             const JointLimits& limits, LimitReport& report) {
  report = LimitReport{};
  PerJoint<float> out{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto bit = static_cast<std::uint8_t>(1u << i);
    if (!math::is_finite(torque[i]) || !math::is_finite(theta[i]) || !math::is_finite(omega[i])) {
      report.not_finite |= bit;
      out[i] = 0.0f;
      continue;
    }
    out[i] = math::clamp(torque[i], -limits.torque[i], limits.torque[i]);
    if (out[i] != torque[i]) report.torque_saturated |= bit;
    if (math::abs(omega[i]) > limits.velocity_rad_s[i]) report.over_velocity |= bit;
    if (limits.out_of_range(i, theta[i])) report.out_of_range |= bit;
  }
  return out;
}

}  // namespace turner::control

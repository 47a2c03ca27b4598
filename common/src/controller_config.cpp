#include "turner/control/controller_config.hpp"

#include "turner/math/scalar.hpp"
#include "turner/robot/crane_x7.hpp"

namespace turner::control {

ControllerConfig paper_config() {
  return ControllerConfig{
      .period_s = crane_x7::kControlPeriod_s,
      .gains = {crane_x7::kKp, crane_x7::kKd, crane_x7::kKf},
      .cutoff_rad_s = crane_x7::kCutoff_rad_s,
      .leader = kLeaderModel,
      .follower = kFollowerModel,
      .limits = {crane_x7::kStallTorque, crane_x7::kVelocityLimit_rad_s, crane_x7::kAngleMin_rad,
                 crane_x7::kAngleMax_rad},
      .theta3_hold_rad = 0.0f,
  };
}

const char* parameter_name(ConfigParameter p) {
  switch (p) {
    case ConfigParameter::period: return "control period";
    case ConfigParameter::kp: return "position gain Kp";
    case ConfigParameter::kd: return "velocity gain Kd";
    case ConfigParameter::kf: return "force gain Kf";
    case ConfigParameter::cutoff: return "cut-off frequency g";
    case ConfigParameter::leader_inertia: return "leader inertia J";
    case ConfigParameter::leader_friction: return "leader friction D";
    case ConfigParameter::leader_gravity: return "leader gravity coefficient M";
    case ConfigParameter::follower_inertia: return "follower inertia J";
    case ConfigParameter::follower_friction: return "follower friction D";
    case ConfigParameter::follower_gravity: return "follower gravity coefficient M";
    case ConfigParameter::torque_limit: return "torque limit";
    case ConfigParameter::velocity_limit: return "velocity limit";
    case ConfigParameter::angle_range: return "angle range";
    case ConfigParameter::theta3_hold: return "theta3 hold angle";
    case ConfigParameter::angle_tolerance: return "angle range tolerance";
  }
  return "unknown parameter";
}

const char* problem_text(ConfigProblem p) {
  switch (p) {
    case ConfigProblem::not_finite: return "is not a finite number";
    case ConfigProblem::not_positive: return "must be greater than zero";
    case ConfigProblem::negative: return "must not be negative";
    case ConfigProblem::too_fast: return "must be below the Nyquist frequency pi/period";
    case ConfigProblem::empty_range: return "must have its minimum below its maximum";
    case ConfigProblem::outside_range: return "must lie within the joint's angle range";
  }
  return "is invalid";
}

namespace {

std::size_t append(std::span<char> out, std::size_t at, const char* text) {
  while (*text != '\0' && at + 1 < out.size()) out[at++] = *text++;
  return at;
}

enum class Sign : std::uint8_t { positive, non_negative, any };

std::optional<ConfigProblem> check(float value, Sign sign) {
  if (!math::is_finite(value)) return ConfigProblem::not_finite;
  if (sign == Sign::positive && !(value > 0.0f)) return ConfigProblem::not_positive;
  if (sign == Sign::non_negative && value < 0.0f) return ConfigProblem::negative;
  return std::nullopt;
}

std::optional<ConfigError> check_joints(const PerJoint<float>& values, ConfigParameter parameter, Sign sign) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (const auto problem = check(values[i], sign)) {
      return ConfigError{parameter, static_cast<std::uint8_t>(i + 1), *problem};
    }
  }
  return std::nullopt;
}

// Gravity coefficients may have either sign: it depends on the joints' angle convention (in
// the servos' convention, θ2 leaning forward is negative and M1 comes out negative).
std::optional<ConfigError> check_gravity(const crane_x7::GravityCoefficients& m, ConfigParameter parameter) {
  const float values[] = {m.m1, m.m2, m.m3};
  for (std::uint8_t n = 0; n < 3; ++n) {
    if (const auto problem = check(values[n], Sign::any)) {
      return ConfigError{parameter, static_cast<std::uint8_t>(n + 1), *problem};
    }
  }
  return std::nullopt;
}

std::optional<ConfigError> check_arm(const ArmModel& arm, ConfigParameter inertia, ConfigParameter friction,
                                     ConfigParameter gravity) {
  if (auto e = check_joints(arm.inertia, inertia, Sign::positive)) return e;
  if (auto e = check_joints(arm.friction, friction, Sign::non_negative)) return e;
  return check_gravity(arm.gravity, gravity);
}

}  // namespace

std::size_t describe(const ConfigError& error, std::span<char> out) {
  if (out.empty()) return 0;
  std::size_t at = append(out, 0, parameter_name(error.parameter));
  const char digit[] = {static_cast<char>('0' + error.index % 10), '\0'};
  const bool gravity =
      error.parameter == ConfigParameter::leader_gravity || error.parameter == ConfigParameter::follower_gravity;
  if (error.index != 0) {
    if (!gravity) at = append(out, at, " of joint ");
    at = append(out, at, digit);
  }
  at = append(out, at, " ");
  at = append(out, at, problem_text(error.problem));
  out[at] = '\0';
  return at;
}

std::optional<ConfigError> validate(const ControllerConfig& config) {
  if (const auto problem = check(config.period_s, Sign::positive)) {
    return ConfigError{ConfigParameter::period, 0, *problem};
  }
  if (auto e = check_joints(config.gains.kp, ConfigParameter::kp, Sign::positive)) return e;
  if (auto e = check_joints(config.gains.kd, ConfigParameter::kd, Sign::positive)) return e;
  if (auto e = check_joints(config.gains.kf, ConfigParameter::kf, Sign::non_negative)) return e;
  if (auto e = check_joints(config.cutoff_rad_s, ConfigParameter::cutoff, Sign::positive)) return e;
  const float nyquist_rad_s = 3.14159265f / config.period_s;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (config.cutoff_rad_s[i] >= nyquist_rad_s) {
      return ConfigError{ConfigParameter::cutoff, static_cast<std::uint8_t>(i + 1), ConfigProblem::too_fast};
    }
  }
  if (auto e = check_arm(config.leader, ConfigParameter::leader_inertia, ConfigParameter::leader_friction,
                         ConfigParameter::leader_gravity)) {
    return e;
  }
  if (auto e = check_arm(config.follower, ConfigParameter::follower_inertia, ConfigParameter::follower_friction,
                         ConfigParameter::follower_gravity)) {
    return e;
  }
  if (auto e = check_joints(config.limits.torque, ConfigParameter::torque_limit, Sign::positive)) return e;
  if (auto e = check_joints(config.limits.velocity_rad_s, ConfigParameter::velocity_limit, Sign::positive)) return e;
  if (auto e = check_joints(config.limits.angle_min_rad, ConfigParameter::angle_range, Sign::any)) return e;
  if (auto e = check_joints(config.limits.angle_max_rad, ConfigParameter::angle_range, Sign::any)) return e;
  if (const auto problem = check(config.limits.angle_tolerance_rad, Sign::non_negative)) {
    return ConfigError{ConfigParameter::angle_tolerance, 0, *problem};
  }
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!(config.limits.angle_min_rad[i] < config.limits.angle_max_rad[i])) {
      return ConfigError{ConfigParameter::angle_range, static_cast<std::uint8_t>(i + 1), ConfigProblem::empty_range};
    }
  }
  if (const auto problem = check(config.theta3_hold_rad, Sign::any)) {
    return ConfigError{ConfigParameter::theta3_hold, 3, *problem};
  }
  const std::size_t j3 = joint(3);
  if (config.theta3_hold_rad < config.limits.angle_min_rad[j3] ||
      config.theta3_hold_rad > config.limits.angle_max_rad[j3]) {
    return ConfigError{ConfigParameter::theta3_hold, 3, ConfigProblem::outside_range};
  }
  return std::nullopt;
}

}  // namespace turner::control

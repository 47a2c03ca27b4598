// Everything the bilateral controller is configured with, its paper defaults, and the
// check that refuses a configuration the loop cannot run safely with.
#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "turner/control/arm_model.hpp"
#include "turner/robot/joints.hpp"

namespace turner::control {

struct Gains {
  PerJoint<float> kp;  // K_p of eq. (5) [1/s²]
  PerJoint<float> kd;  // K_d of eq. (6) [1/s]
  PerJoint<float> kf;  // K_f of eq. (7) [-]
};

struct JointLimits {
  PerJoint<float> torque;          // |τ| the motor may be commanded [N·m]
  PerJoint<float> velocity_rad_s;  // |θ̇| beyond which a fault is reported
  PerJoint<float> angle_min_rad;
  PerJoint<float> angle_max_rad;
  // An arm pressed against a joint's stop reads at it or a count past it (the stop gives a
  // little, the encoder rounds): that is the joint at its limit, not a fault. Past the range
  // by more than this, it is.
  float angle_tolerance_rad = 2.0f * 3.14159265f / 180.0f;

  // θ of joint i (0-based) beyond its range and the tolerance; non-finite θ counts as beyond.
  [[nodiscard]] bool out_of_range(std::size_t i, float theta) const {
    return !(theta >= angle_min_rad[i] - angle_tolerance_rad && theta <= angle_max_rad[i] + angle_tolerance_rad);
  }
};

struct ControllerConfig {
  float period_s;
  Gains gains;
  PerJoint<float> cutoff_rad_s;  // g of the pseudo-differentiator and the observers
  ArmModel leader;
  ArmModel follower;
  JointLimits limits;
  float theta3_hold_rad;  // θ3 is redundant and held by position control (Sec. IV-A)
};

// Tables I and II, the cut-offs of Sec. III-C, and the servo limits.
ControllerConfig paper_config();

enum class ConfigParameter : std::uint8_t {
  period,
  kp,
  kd,
  kf,
  cutoff,
  leader_inertia,
  leader_friction,
  leader_gravity,
  follower_inertia,
  follower_friction,
  follower_gravity,
  torque_limit,
  velocity_limit,
  angle_range,
  theta3_hold,
  angle_tolerance,
};

enum class ConfigProblem : std::uint8_t {
  not_finite,
  not_positive,   // must be > 0
  negative,       // must be ≥ 0
  too_fast,       // a cut-off at or above the Nyquist frequency π/Δt
  empty_range,    // min ≥ max
  outside_range,  // θ3's hold angle outside θ3's limits
};

struct ConfigError {
  ConfigParameter parameter;
  // θ_n (1…8) for per-joint parameters, n of M_n (1…3) for gravity coefficients, 0 otherwise.
  std::uint8_t index;
  ConfigProblem problem;
};

const char* parameter_name(ConfigParameter p);
const char* problem_text(ConfigProblem p);

// "position gain Kp of joint 3 must be greater than zero" into out, NUL-terminated and truncated to fit;
// returns the number of characters written, excluding the NUL.
std::size_t describe(const ConfigError& error, std::span<char> out);

// The first problem found, or nothing when the configuration is usable.
std::optional<ConfigError> validate(const ControllerConfig& config);

}  // namespace turner::control

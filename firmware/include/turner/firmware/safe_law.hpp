// The torque of an arm nobody commands: gravity compensation plus damping,
//   τ = m_grav(θ) − c·θ̇,   c_i = kSafeDamping_per_s · J_i,
// with m_grav the gravity terms of eqs. (10) and (12) (the model torque at θ̇ = 0). It is
// the SAFE mode's law for both arms, and the leader's whenever it is not teleoperated, so
// that an operator can move it freely. Each arm keeps its own reaction-force observer
// (eqs. 18–25) fed with the torque really applied, so θ̇ and τ_res are known in every mode.
#pragma once

#include <algorithm>

#include "turner/control/controller_config.hpp"
#include "turner/control/reaction_force_observer.hpp"
#include "turner/hal/joint_bus.hpp"

namespace turner::firmware {

// A damping time constant of 50 ms on the nominal inertia: motion dies out within a few
// tenths of a second without fighting an operator who moves the arm.
inline constexpr float kSafeDamping_per_s = 20.0f;

class SafeLaw {
 public:
  void configure(const control::ControllerConfig& config) {
    config_ = config;
    leader_ = control::ReactionForceObserver(config.leader, config.cutoff_rad_s, config.period_s);
    follower_ = control::ReactionForceObserver(config.follower, config.cutoff_rad_s, config.period_s);
  }

  void reset(const PerJoint<float>& theta_leader, const PerJoint<float>& theta_follower) {
    leader_.reset(theta_leader);
    follower_.reset(theta_follower);
  }

  // θ at this tick and the torque applied since the last one.
  const control::ArmResponse& update(hal::Arm arm, const PerJoint<float>& theta, const PerJoint<float>& applied) {
    return observer(arm).update(theta, applied);
  }

  [[nodiscard]] const control::ArmResponse& response(hal::Arm arm) const {
    return arm == hal::Arm::leader ? leader_.response() : follower_.response();
  }

  [[nodiscard]] PerJoint<float> torque(hal::Arm arm) const {
    const control::ArmModel& model = arm == hal::Arm::leader ? config_.leader : config_.follower;
    const control::ArmResponse& r = response(arm);
    const PerJoint<float> gravity = control::model_torque(model, r.theta, PerJoint<float>{});
    PerJoint<float> tau{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const float limit = config_.limits.torque[i];
      tau[i] = std::clamp(gravity[i] - kSafeDamping_per_s * model.inertia[i] * r.omega[i], -limit, limit);
    }
    return tau;
  }

 private:
  control::ReactionForceObserver& observer(hal::Arm arm) { return arm == hal::Arm::leader ? leader_ : follower_; }

  control::ControllerConfig config_{};
  control::ReactionForceObserver leader_;
  control::ReactionForceObserver follower_;
};

}  // namespace turner::firmware

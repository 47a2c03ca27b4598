// The laws of an arm that is not in the bilateral pair, with a reaction-force observer per
// arm (eqs. 18–25) fed with the torque really applied, so θ̇ and τ_res are known in every
// mode:
//   safe   gravity compensation plus damping, τ = m_grav(θ) − c·θ̇, c_i = kSafeDamping_per_s·J_i,
//          with m_grav the gravity terms of eqs. (10) and (12) (the model torque at θ̇ = 0):
//          SAFE mode, both arms; no position is held, nothing is driven
//   hold   position control towards a pose with the gains of eq. (5) and the disturbance
//          estimate of eq. (17) added, τ = J·(K_p·(θ_hold − θ) − K_d·θ̇) + τ̂_dis: the leader
//          while the pair is not teleoperated (idle, autonomous), so it stays where it is
//          instead of sinking under the gravity the model does not cover
#pragma once

#include <algorithm>

#include "turner/control/controller_config.hpp"
#include "turner/control/reaction_force_observer.hpp"
#include "turner/hal/joint_bus.hpp"
#include "turner/math/scalar.hpp"

namespace turner::firmware {

// A damping time constant of 50 ms on the nominal inertia: motion dies out within a few
// tenths of a second without fighting an operator who moves the arm.
inline constexpr float kSafeDamping_per_s = 20.0f;

class ArmLaws {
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

  [[nodiscard]] PerJoint<float> safe_torque(hal::Arm arm) const {
    const control::ArmModel& m = model(arm);
    const control::ArmResponse& r = response(arm);
    const PerJoint<float> gravity = control::model_torque(m, r.theta, PerJoint<float>{});
    PerJoint<float> tau{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      tau[i] = gravity[i] - kSafeDamping_per_s * m.inertia[i] * r.omega[i];
    }
    return limited(tau);
  }

  // The gravity terms at the last angles alone: what an arm gets when its angles stopped
  // arriving (no velocity to damp with, no position to hold).
  [[nodiscard]] PerJoint<float> gravity_torque(hal::Arm arm) const {
    return limited(control::model_torque(model(arm), response(arm).theta, PerJoint<float>{}));
  }

  [[nodiscard]] PerJoint<float> hold_torque(hal::Arm arm, const PerJoint<float>& pose) const {
    const control::ArmModel& m = model(arm);
    const control::ArmResponse& r = response(arm);
    const PerJoint<float>& disturbance = (arm == hal::Arm::leader ? leader_ : follower_).disturbance();
    PerJoint<float> tau{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const float pd = config_.gains.kp[i] * (pose[i] - r.theta[i]) - config_.gains.kd[i] * r.omega[i];  // eq. (5)
      tau[i] = m.inertia[i] * pd + disturbance[i];                                                       // eq. (17)
    }
    return limited(tau);
  }

 private:
  control::ReactionForceObserver& observer(hal::Arm arm) { return arm == hal::Arm::leader ? leader_ : follower_; }
  [[nodiscard]] const control::ArmModel& model(hal::Arm arm) const {
    return arm == hal::Arm::leader ? config_.leader : config_.follower;
  }
  [[nodiscard]] PerJoint<float> limited(PerJoint<float> tau) const {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const float limit = config_.limits.torque[i];
      tau[i] = math::is_finite(tau[i]) ? std::clamp(tau[i], -limit, limit) : 0.0f;
    }
    return tau;
  }

  control::ControllerConfig config_{};
  control::ReactionForceObserver leader_;
  control::ReactionForceObserver follower_;
};

}  // namespace turner::firmware

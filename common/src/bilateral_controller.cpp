#include "turner/control/bilateral_controller.hpp"

namespace turner::control {

std::optional<ConfigError> BilateralController::configure(const ControllerConfig& config) {
  if (const auto error = validate(config)) return error;
  config_ = config;
  leader_observer_ = ReactionForceObserver(config.leader, config.cutoff_rad_s, config.period_s);
  follower_observer_ = ReactionForceObserver(config.follower, config.cutoff_rad_s, config.period_s);
  configured_ = true;
  reset(PerJoint<float>{}, PerJoint<float>{});
  return std::nullopt;
}

void BilateralController::reset(const PerJoint<float>& theta_leader, const PerJoint<float>& theta_follower) {
  leader_observer_.reset(theta_leader);
  follower_observer_.reset(theta_follower);
  // The held torque that goes with the primed observers: the gravity load, so the first
  // period's disturbance estimate sees no jump.
  finish(step_.leader, leader_observer_, PerJoint<float>{});
  finish(step_.follower, follower_observer_, PerJoint<float>{});
}

void BilateralController::finish(ArmStep& arm, const ReactionForceObserver& observer,
                                 const PerJoint<float>& tau_ref) const {
  if (!configured_) {
    arm = ArmStep{};
    return;
  }
  arm.response = observer.response();
  arm.tau_dis = observer.disturbance();
  arm.tau_ref = tau_ref;
  PerJoint<float> compensated{};
  for (std::size_t i = 0; i < kJointCount; ++i) compensated[i] = tau_ref[i] + arm.tau_dis[i];
  arm.tau_motor = limit_torque(compensated, arm.response.theta, arm.response.omega, config_.limits, arm.limits);
}

const BilateralStep& BilateralController::tick(const PerJoint<float>& theta_leader,
                                               const PerJoint<float>& theta_follower) {
  const ArmResponse& leader = leader_observer_.update(theta_leader, step_.leader.tau_motor);
  const ArmResponse& follower = follower_observer_.update(theta_follower, step_.follower.tau_motor);
  const BilateralReferences refs = four_channel_references(
      config_.gains, config_.leader.inertia, config_.follower.inertia, leader, follower, config_.theta3_hold_rad);
  finish(step_.leader, leader_observer_, refs.leader);
  finish(step_.follower, follower_observer_, refs.follower);
  return step_;
}

const ArmStep& BilateralController::tick_follower(const ArmResponse& leader_command,
                                                  const PerJoint<float>& theta_follower) {
  const ArmResponse& follower = follower_observer_.update(theta_follower, step_.follower.tau_motor);
  const PerJoint<float> ref =
      follower_reference(config_.gains, config_.follower.inertia, leader_command, follower, config_.theta3_hold_rad);
  finish(step_.follower, follower_observer_, ref);
  return step_.follower;
}

}  // namespace turner::control

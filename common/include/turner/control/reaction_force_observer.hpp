// Sensorless reaction torque of one arm, eqs. (18)–(25): τ_res = τ̂_dis − m(θ, θ̇), with the
// disturbance τ̂_dis from eq. (17) per joint and m the friction and gravity model of
// arm_model.hpp. θ̇ comes from the pseudo-differentiator, as on the robot.
#pragma once

#include "turner/control/arm_model.hpp"
#include "turner/control/arm_response.hpp"
#include "turner/control/disturbance_observer.hpp"
#include "turner/control/pseudo_differentiator.hpp"

namespace turner::control {

class ReactionForceObserver {
 public:
  ReactionForceObserver() = default;
  // Parameters are checked by validate() in controller_config.hpp before they get here.
  ReactionForceObserver(const ArmModel& model, const PerJoint<float>& cutoff_rad_s, float period_s);

  void reset(const PerJoint<float>& theta);

  // theta: encoder angles at tick k; applied_torque: motor torques held since k−1.
  const ArmResponse& update(const PerJoint<float>& theta, const PerJoint<float>& applied_torque);

  [[nodiscard]] const ArmResponse& response() const { return response_; }
  [[nodiscard]] const PerJoint<float>& disturbance() const { return disturbance_; }

 private:
  ArmModel model_{};
  PerJoint<PseudoDifferentiator> differentiators_{};
  PerJoint<DisturbanceObserver> observers_{};
  ArmResponse response_{};
  PerJoint<float> disturbance_{};
};

}  // namespace turner::control

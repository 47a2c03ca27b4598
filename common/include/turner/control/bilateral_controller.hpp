// One 2 ms control period of the leader–follower pair: encoder angles in, motor torques out.
//   θ → pseudo-differentiator → θ̇;  DOB (eq. 17) → τ̂_dis;  RFOB (eqs. 18–25) → τ_res;
//   eqs. (3)–(4) → τ_ref;  τ_motor = limit(τ_ref + τ̂_dis)  (disturbance compensation).
// The applied (limited) torque is what the DOB sees in the next period, so saturation does
// not corrupt the disturbance estimate.
//
// Memory: about 1.8 KiB, all inside the object; no call allocates. The object is meant to
// live in static storage and be configured in place, so no copy of it is ever made.
#pragma once

#include "turner/control/controller_config.hpp"
#include "turner/control/four_channel_law.hpp"
#include "turner/control/limit_report.hpp"
#include "turner/control/reaction_force_observer.hpp"

namespace turner::control {

struct ArmStep {
  ArmResponse response;       // θ, θ̇, τ_res at this tick
  PerJoint<float> tau_dis;    // τ̂_dis, eq. (17)
  PerJoint<float> tau_ref;    // eq. (3) or (4)
  PerJoint<float> tau_motor;  // sent to the motor, held until the next tick
  LimitReport limits;
};

struct BilateralStep {
  ArmStep leader;
  ArmStep follower;
};

class BilateralController {
 public:
  // Unconfigured: ticks command zero torque until configure() succeeds.
  BilateralController() = default;
  BilateralController(const BilateralController&) = delete;
  BilateralController& operator=(const BilateralController&) = delete;

  // Takes a configuration that validate() accepts and resets both arms to rest at zero;
  // otherwise keeps the previous one and returns the problem, naming the parameter.
  std::optional<ConfigError> configure(const ControllerConfig& config);
  [[nodiscard]] bool configured() const { return configured_; }

  // Both arms at rest at the given angles, the observers primed with the gravity load.
  void reset(const PerJoint<float>& theta_leader, const PerJoint<float>& theta_follower);

  // Teleoperation: both arms measured, eqs. (3) and (4).
  const BilateralStep& tick(const PerJoint<float>& theta_leader, const PerJoint<float>& theta_follower);

  // Autonomous operation: the leader's response is a command, eq. (4) alone drives the
  // follower. The leader half of step() is left as it was.
  const ArmStep& tick_follower(const ArmResponse& leader_command, const PerJoint<float>& theta_follower);

  [[nodiscard]] const BilateralStep& step() const { return step_; }
  [[nodiscard]] const ControllerConfig& config() const { return config_; }

 private:
  void finish(ArmStep& arm, const ReactionForceObserver& observer, const PerJoint<float>& tau_ref) const;

  bool configured_ = false;
  ControllerConfig config_{};
  ReactionForceObserver leader_observer_;
  ReactionForceObserver follower_observer_;
  BilateralStep step_{};
};

}  // namespace turner::control

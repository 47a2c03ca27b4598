// A teleoperation run of plant::TeleopScenario on the bilateral rig, and the figures that say
// how well the four-channel controller does its two jobs: position tracking (eq. 1) and
// force transparency (eq. 2).
#pragma once

#include <array>

#include "turner/control/controller_config.hpp"
#include "turner/plant/teleop_scenario.hpp"

namespace turner::sim {

struct TeleopRigFigures {
  double free_motion_position_error_rad = 0.0;        // max |θ_l − θ_f| before contact, any joint
  double contact_time_s = -1.0;                       // when the follower first touched the wall
  std::array<double, 8> steady_position_error_rad{};  // mean |θ_l − θ_f| over the last second
  std::array<double, 8> steady_force_error_Nm{};      // mean |τ_l + τ_f| over the last second
  double transient_force_rms_Nm = 0.0;                // θ1's |τ_l + τ_f| from the start to 2 s after the approach
  double hand_torque_Nm = 0.0;                        // θ1, steady: what the operator feels
  double wall_torque_Nm = 0.0;                        // θ1, steady: what the follower meets
  double leader_theta1_rad = 0.0;                     // steady: where the hand was stopped
};

// Throws std::invalid_argument, naming the option, when the scenario or duration is out of
// range or the controller configuration is refused.
TeleopRigFigures run_teleop_rig(const control::ControllerConfig& config, const plant::TeleopScenario& scenario,
                                double duration_s);

}  // namespace turner::sim

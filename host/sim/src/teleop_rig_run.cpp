#include "turner/sim/teleop_rig_run.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "turner/control/bilateral_controller.hpp"

namespace turner::sim {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void check(const plant::TeleopScenario& s, double duration_s) {
  require(std::isfinite(s.approach_s) && s.approach_s > 0.0f && s.approach_s <= 60.0f,
          "approach time must be in (0, 60] s");
  require(std::isfinite(duration_s) && duration_s >= s.approach_s + 3.0 && duration_s <= 600.0,
          "duration must be at least the approach time + 3 s (the last second is averaged) and at most 600 s");
  require(std::isfinite(s.wall_stiffness) && s.wall_stiffness > 0.0f && s.wall_stiffness <= 1000.0f,
          "wall stiffness must be in (0, 1000] N·m/rad");
  require(std::isfinite(s.hand_stiffness) && s.hand_stiffness > 0.0f && s.hand_stiffness <= 100.0f,
          "hand stiffness must be in (0, 100] N·m/rad");
  require(std::isfinite(s.wall_rad) && s.wall_rad > 0.0f && s.wall_rad < 2.5f,
          "wall position must be in (0, 2.5) rad: ahead of θ1's start at 0 and within its ±157° range");
  require(std::isfinite(s.hand_target_rad) && s.hand_target_rad > s.wall_rad && s.hand_target_rad < 2.7f,
          "hand target must lie beyond the wall and within θ1's ±157° range");
}

}  // namespace

TeleopRigFigures run_teleop_rig(const control::ControllerConfig& config, const plant::TeleopScenario& scenario,
                                double duration_s) {
  check(scenario, duration_s);
  static control::BilateralController controller;
  if (const auto error = controller.configure(config)) {
    char text[128];
    control::describe(*error, text);
    throw std::invalid_argument(std::string("controller configuration refused: ") + text);
  }
  plant::BilateralRig rig(controller, plant::TeleopScenario::kStart, scenario.hand(), scenario.wall());

  TeleopRigFigures f;
  const double period = config.period_s;
  const int ticks = static_cast<int>(std::lround(duration_s / period));
  const int averaged = static_cast<int>(std::lround(1.0 / period));
  const int transient_end = static_cast<int>(std::lround((scenario.approach_s + 2.0) / period));
  for (int k = 0; k < ticks; ++k) {
    const double t = k * period;
    const control::BilateralStep& step = rig.step(scenario.hand_target(static_cast<float>(t)));
    if (f.contact_time_s < 0.0 && rig.follower().theta()[0] >= scenario.wall_rad) f.contact_time_s = t;
    const bool steady = k >= ticks - averaged;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const double position_error = std::abs(step.leader.response.theta[i] - step.follower.response.theta[i]);
      if (f.contact_time_s < 0.0) {
        f.free_motion_position_error_rad = std::max(f.free_motion_position_error_rad, position_error);
      }
      if (steady) {
        f.steady_position_error_rad[i] += position_error / averaged;
        f.steady_force_error_Nm[i] += std::abs(step.leader.response.tau[i] + step.follower.response.tau[i]) / averaged;
      }
    }
    if (k < transient_end) {
      const double e = step.leader.response.tau[0] + step.follower.response.tau[0];
      f.transient_force_rms_Nm += e * e / transient_end;
    }
    if (steady) {
      f.hand_torque_Nm += rig.hand_torque()[0] / averaged;
      f.wall_torque_Nm += rig.wall_torque() / averaged;
      f.leader_theta1_rad += rig.leader().theta()[0] / averaged;
    }
  }
  f.transient_force_rms_Nm = std::sqrt(f.transient_force_rms_Nm);
  return f;
}

}  // namespace turner::sim

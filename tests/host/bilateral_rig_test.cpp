// Four-channel bilateral control (eqs. 1–4) on two arms with the dynamics of eqs. (9)–(16):
// an operator's hand moves the leader, the follower's θ1 meets a stiff wall. In steady
// contact the arms must agree in position (eq. 1) and the reaction torques must cancel
// (eq. 2), so the hand feels the wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "turner/sim/teleop_rig_run.hpp"

namespace {

using namespace turner;

constexpr double kDuration_s = 5.0;

TEST(BilateralRig, ContactDrivesPositionAndForceErrorsToSmallSteadyValues) {
  const auto f = sim::run_teleop_rig(control::paper_config(), plant::TeleopScenario{}, kDuration_s);
  double worst_position = 0.0;
  double worst_force = 0.0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    std::printf("  theta%zu: steady |theta_l - theta_f| %.5f rad, |tau_l + tau_f| %.5f N·m\n", i + 1,
                f.steady_position_error_rad[i], f.steady_force_error_Nm[i]);
    if (i == joint(3)) continue;  // θ3 is held by position control, not bilateral
    worst_position = std::max(worst_position, f.steady_position_error_rad[i]);
    worst_force = std::max(worst_force, f.steady_force_error_Nm[i]);
  }
  std::printf("free motion max |theta_l - theta_f| %.4f rad\n", f.free_motion_position_error_rad);
  EXPECT_GE(f.contact_time_s, 0.0) << "the follower never reached the wall";
  EXPECT_LT(worst_position, 0.005);  // about 3 encoder counts
  EXPECT_LT(worst_force, 0.02);      // under 2 % of the 1.1 N·m contact torque
  EXPECT_LT(f.free_motion_position_error_rad, 0.02);
}

TEST(BilateralRig, TheLeaderFeelsTheContact) {
  const plant::TeleopScenario scenario;
  const auto f = sim::run_teleop_rig(control::paper_config(), scenario, kDuration_s);
  // The hand is stopped near the wall instead of reaching its 0.5 rad target, and pushes
  // with the wall's torque: K_h·(0.5 − θ) = K_w·(θ − 0.25) gives θ ≈ 0.278 rad, 1.11 N·m.
  std::printf("hand torque %.4f N·m, wall torque %.4f N·m, leader theta1 %.4f rad (transparent: %.4f)\n",
              f.hand_torque_Nm, f.wall_torque_Nm, f.leader_theta1_rad, scenario.transparent_theta1());
  EXPECT_NEAR(f.leader_theta1_rad, scenario.transparent_theta1(), 0.005);
  EXPECT_GT(f.wall_torque_Nm, 1.0);
  EXPECT_NEAR(f.hand_torque_Nm, f.wall_torque_Nm, 0.02 * f.wall_torque_Nm);
}

// At rest the reaction torques balance whatever K_f is: a DOB-compensated joint yields to a
// constant load like a damper, so the arms only stop once the loads cancel. The force
// channel is what makes the balance hold while moving into contact.
TEST(BilateralRig, TheForceChannelKeepsTheForcesBalancedDuringContact) {
  control::ControllerConfig no_force_channel = control::paper_config();
  no_force_channel.gains.kf.fill(0.0f);
  const double with = sim::run_teleop_rig(control::paper_config(), {}, kDuration_s).transient_force_rms_Nm;
  const double without = sim::run_teleop_rig(no_force_channel, {}, kDuration_s).transient_force_rms_Nm;
  std::printf(
      "rms |tau_l + tau_f| of joint 1 over approach and contact: %.4f N·m with the paper's Kf, %.4f N·m "
      "with Kf = 0\n",
      with, without);
  EXPECT_LT(with, 0.5 * without);
}

TEST(BilateralRig, OutOfRangeScenarioIsRefusedNamingTheOption) {
  plant::TeleopScenario s;
  s.hand_target_rad = 0.1f;  // before the wall
  EXPECT_THROW(
      {
        try {
          sim::run_teleop_rig(control::paper_config(), s, kDuration_s);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("hand target"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  control::ControllerConfig bad = control::paper_config();
  bad.leader.inertia[0] = 0.0f;
  EXPECT_THROW(sim::run_teleop_rig(bad, {}, kDuration_s), std::invalid_argument);
}

}  // namespace

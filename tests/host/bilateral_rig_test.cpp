// Four-channel bilateral control (eqs. 1–4) on two arms with the dynamics of eqs. (9)–(16):
// an operator's hand moves the leader, the follower's θ1 meets a stiff wall. In steady
// contact the arms must agree in position (eq. 1) and the reaction torques must cancel
// (eq. 2), so the hand feels the wall.
#include "turner/plant/bilateral_rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace turner;

constexpr PerJoint<float> kStart = {0.0f, 0.3f, 0.0f, -1.2f, 0.0f, 0.4f, 0.0f, 0.3f};
constexpr float kWall_rad = 0.25f;
constexpr float kWallStiffness = 40.0f;  // [N·m/rad]
constexpr float kHandStiffness = 5.0f;
constexpr float kTarget1_rad = 0.5f;  // beyond the wall: the hand keeps pushing

plant::Hand hand() {
  plant::Hand h{};
  h.stiffness.fill(kHandStiffness);
  h.damping.fill(0.3f);
  return h;
}

// The hand's target: θ1 goes past the wall and θ6 sweeps within a second (smoothstep), then
// both hold.
PerJoint<float> target(float t) {
  const float s = t >= 1.0f ? 1.0f : t * t * (3.0f - 2.0f * t);
  PerJoint<float> q = kStart;
  q[0] = kTarget1_rad * s;
  q[5] = kStart[5] + 0.4f * s;
  return q;
}

struct Figures {
  double free_motion_position_error = 0.0;  // max |θ_l − θ_f| before contact
  PerJoint<double> position_error{};        // steady |θ_l − θ_f|, mean over the last second
  PerJoint<double> force_error{};           // steady |τ_l + τ_f|
  double hand_torque = 0.0;                 // joint 1, steady
  double wall_torque = 0.0;
  double leader_theta1 = 0.0;
  double transient_force_rms = 0.0;  // joint 1, |τ_l + τ_f| over the first 3 s (approach and contact)
};

Figures run(const control::ControllerConfig& config = control::paper_config()) {
  control::BilateralController controller;
  EXPECT_FALSE(controller.configure(config).has_value());
  plant::BilateralRig rig(controller, kStart, hand(), plant::Wall{0, kWall_rad, kWallStiffness, 0.2f});
  Figures f;
  constexpr int kTicks = 2500;  // 5 s
  constexpr int kAveraged = 500;
  for (int k = 0; k < kTicks; ++k) {
    const float t = static_cast<float>(k) * controller.config().period_s;
    const auto& s = rig.step(target(t));
    if (rig.follower().theta()[0] < kWall_rad) {
      for (std::size_t i = 0; i < kJointCount; ++i) {
        f.free_motion_position_error =
            std::max(f.free_motion_position_error,
                     std::abs(static_cast<double>(s.leader.response.theta[i] - s.follower.response.theta[i])));
      }
    }
    if (k < 1500) {
      const double e = s.leader.response.tau[0] + s.follower.response.tau[0];
      f.transient_force_rms += e * e / 1500.0;
    }
    if (k >= kTicks - kAveraged) {
      for (std::size_t i = 0; i < kJointCount; ++i) {
        f.position_error[i] += std::abs(s.leader.response.theta[i] - s.follower.response.theta[i]) / kAveraged;
        f.force_error[i] += std::abs(s.leader.response.tau[i] + s.follower.response.tau[i]) / kAveraged;
      }
      f.hand_torque += rig.hand_torque()[0] / kAveraged;
      f.wall_torque += rig.wall_torque() / kAveraged;
      f.leader_theta1 += rig.leader().theta()[0] / kAveraged;
    }
  }
  f.transient_force_rms = std::sqrt(f.transient_force_rms);
  return f;
}

TEST(BilateralRig, ContactDrivesPositionAndForceErrorsToSmallSteadyValues) {
  const Figures f = run();
  double worst_position = 0.0;
  double worst_force = 0.0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (i == joint(3)) continue;  // θ3 is held by position control, not bilateral
    worst_position = std::max(worst_position, f.position_error[i]);
    worst_force = std::max(worst_force, f.force_error[i]);
  }
  std::printf("steady |theta_l - theta_f| max %.5f rad (joint 1: %.5f), |tau_l + tau_f| max %.5f N·m "
              "(joint 1: %.5f); free motion max |theta_l - theta_f| %.4f rad\n",
              worst_position, f.position_error[0], worst_force, f.force_error[0], f.free_motion_position_error);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    std::printf("  theta%zu: |theta_l - theta_f| %.5f rad, |tau_l + tau_f| %.5f N·m\n", i + 1, f.position_error[i],
                f.force_error[i]);
  }
  EXPECT_LT(worst_position, 0.005);  // about 3 encoder counts
  EXPECT_LT(worst_force, 0.02);      // under 2 % of the 1.1 N·m contact torque
}

TEST(BilateralRig, TheLeaderFeelsTheContact) {
  const Figures f = run();
  // The hand is stopped near the wall instead of reaching its 0.5 rad target, and pushes
  // with the wall's torque: K_h·(0.5 − θ) = K_w·(θ − 0.25) gives θ ≈ 0.278 rad, 1.11 N·m.
  std::printf("hand torque %.4f N·m, wall torque %.4f N·m, leader theta1 %.4f rad\n", f.hand_torque, f.wall_torque,
              f.leader_theta1);
  const double expected_theta = (kHandStiffness * kTarget1_rad + kWallStiffness * kWall_rad) /
                                (kHandStiffness + kWallStiffness);
  EXPECT_NEAR(f.leader_theta1, expected_theta, 0.005);
  EXPECT_GT(f.wall_torque, 1.0);
  EXPECT_NEAR(f.hand_torque, f.wall_torque, 0.02 * f.wall_torque);
}

}  // namespace

// At rest the reaction torques balance whatever K_f is: a DOB-compensated joint yields to a
// constant load like a damper, so the arms only stop once the loads cancel. The force
// channel is what makes the balance hold while moving into contact.
TEST(BilateralRig, TheForceChannelKeepsTheForcesBalancedDuringContact) {
  control::ControllerConfig no_force_channel = control::paper_config();
  no_force_channel.gains.kf.fill(0.0f);
  const double with = run().transient_force_rms;
  const double without = run(no_force_channel).transient_force_rms;
  std::printf("rms |tau_l + tau_f| of joint 1 over approach and contact: %.4f N·m with the paper's Kf, %.4f N·m "
              "with Kf = 0\n",
              with, without);
  EXPECT_LT(with, 0.5 * without);
}

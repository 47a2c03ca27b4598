// The RFOB (eqs. 18–25) on a simulated follower arm with the paper's J, D and M: a known
// external torque on every joint, while θ1 and θ5 move at constant speed (so the friction
// terms matter) and θ2, θ4 hold a posture where gravity loads them.
#include "turner/control/reaction_force_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "turner/control/bilateral_controller.hpp"
#include "turner/plant/decoupled_arm_plant.hpp"

namespace {

using namespace turner;

TEST(ReactionForceObserver, RecoversAKnownExternalTorqueWithin2Percent) {
  control::BilateralController controller;
  ASSERT_FALSE(controller.configure(control::paper_config()).has_value());
  const PerJoint<float> start = {0.0f, 0.4f, 0.0f, -1.2f, 0.0f, 0.3f, 0.0f, 0.2f};
  const PerJoint<float> external = {0.30f, 0.80f, 0.20f, 0.40f, 0.10f, -0.15f, 0.12f, 0.05f};
  const PerJoint<float> speed = {0.5f, 0.0f, 0.0f, 0.0f, -0.6f, 0.0f, 0.0f, 0.0f};  // [rad/s]
  plant::DecoupledArmPlant arm(controller.config().follower, start);
  controller.reset(arm.encoder(4096.0f), arm.encoder(4096.0f));

  constexpr int kTicks = 2000;  // 4 s: the first 3 s settle, the last second is averaged
  PerJoint<double> mean{};
  PerJoint<double> mean_omega{};
  for (int k = 0; k < kTicks; ++k) {
    const float t = static_cast<float>(k) * controller.config().period_s;
    control::ArmResponse command{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      command.theta[i] = start[i] + speed[i] * t;
      command.omega[i] = speed[i];
    }
    const auto& step = controller.tick_follower(command, arm.encoder(4096.0f));
    arm.advance(step.tau_motor, controller.config().period_s, 20,
                [&](const PerJoint<float>&, const PerJoint<float>&) { return external; });
    if (k >= kTicks - 500) {
      for (std::size_t i = 0; i < kJointCount; ++i) {
        mean[i] += step.response.tau[i] / 500.0;
        mean_omega[i] += step.response.omega[i] / 500.0;
      }
    }
  }
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_NEAR(mean[i], external[i], 0.02 * std::abs(external[i]))
        << "theta" << i + 1 << ": estimated " << mean[i] << " N·m for " << external[i] << " N·m";
  }
  // The friction joints really moved, so their D·θ̇ terms were exercised.
  EXPECT_NEAR(mean_omega[0], 0.5, 0.05);
  EXPECT_NEAR(mean_omega[4], -0.6, 0.05);
}

TEST(ReactionForceObserver, WithoutTheFrictionModelTheEstimateWouldBeOff) {
  // The same moving joint observed with D = 0: the estimate then includes D1·θ̇1 = 0.025 N·m,
  // 8 % of the load, so the 2 % test above can tell a missing friction term.
  control::ArmModel no_friction = control::kFollowerModel;
  no_friction.friction = {};
  control::ReactionForceObserver observer(no_friction, crane_x7::kCutoff_rad_s, crane_x7::kControlPeriod_s);
  plant::DecoupledArmPlant arm(control::kFollowerModel, PerJoint<float>{});
  observer.reset(arm.theta());
  PerJoint<float> torque{};
  for (int k = 0; k < 2000; ++k) {
    observer.update(arm.theta(), torque);
    // Drive θ1 to a constant 0.5 rad/s against a 0.3 N·m load with a velocity loop.
    torque[0] = 0.3f + crane_x7::kD[0] * 0.5f + 0.5f * (0.5f - arm.omega()[0]);
    arm.advance(torque, crane_x7::kControlPeriod_s, 20, [](const PerJoint<float>&, const PerJoint<float>&) {
      PerJoint<float> load{};
      load[0] = 0.3f;
      return load;
    });
  }
  EXPECT_NEAR(observer.response().tau[0], 0.3f + 0.025f, 0.003f);
}

}  // namespace

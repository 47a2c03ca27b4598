#include "turner/control/controller_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "turner/control/bilateral_controller.hpp"

namespace {

using namespace turner;
using namespace turner::control;

std::string text(const ConfigError& e) {
  char buffer[96];
  describe(e, buffer);
  return buffer;
}

TEST(ControllerConfig, PaperConfigurationIsValid) { EXPECT_FALSE(validate(paper_config()).has_value()); }

TEST(ControllerConfig, PaperTablesAreTranscribed) {
  const ControllerConfig c = paper_config();
  EXPECT_EQ(c.gains.kp[2], 961.0f);
  EXPECT_EQ(c.gains.kd[6], 24.0f);
  EXPECT_EQ(c.gains.kf[3], 0.75f);
  EXPECT_EQ(c.leader.inertia[1], 0.113f);
  EXPECT_EQ(c.follower.friction[2], 0.242f);  // D2 belongs to θ3
  EXPECT_EQ(c.follower.friction[1], 0.0f);    // θ2 has gravity terms, no friction term
  EXPECT_EQ(c.leader.gravity.m2, 1.151f);
  EXPECT_EQ(c.follower.gravity.m3, 1.483f);
  EXPECT_EQ(c.cutoff_rad_s[1], 15.0f);
  EXPECT_EQ(c.cutoff_rad_s[2], 20.0f);
  EXPECT_EQ(c.period_s, 0.002f);
}

TEST(ControllerConfig, NegativeGainIsRefusedNamingTheJoint) {
  ControllerConfig c = paper_config();
  c.gains.kp[2] = -1.0f;
  const auto e = validate(c);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->parameter, ConfigParameter::kp);
  EXPECT_EQ(e->index, 3);
  EXPECT_EQ(text(*e), "position gain Kp of joint 3 must be greater than zero");
}

TEST(ControllerConfig, ZeroInertiaIsRefused) {
  ControllerConfig c = paper_config();
  c.follower.inertia[6] = 0.0f;
  const auto e = validate(c);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(text(*e), "follower inertia J of joint 7 must be greater than zero");
}

TEST(ControllerConfig, NonFiniteValuesAreRefused) {
  ControllerConfig c = paper_config();
  c.leader.gravity.m2 = NAN;
  EXPECT_EQ(text(*validate(c)), "leader gravity coefficient M2 is not a finite number");
  c = paper_config();
  c.gains.kf[0] = INFINITY;
  EXPECT_EQ(text(*validate(c)), "force gain Kf of joint 1 is not a finite number");
  c = paper_config();
  c.period_s = NAN;
  EXPECT_EQ(text(*validate(c)), "control period is not a finite number");
}

TEST(ControllerConfig, OtherRangeChecks) {
  ControllerConfig c = paper_config();
  c.gains.kf[4] = -0.1f;
  EXPECT_EQ(text(*validate(c)), "force gain Kf of joint 5 must not be negative");
  c = paper_config();
  c.cutoff_rad_s[7] = 2000.0f;  // above π/2 ms ≈ 1571 rad/s
  EXPECT_EQ(text(*validate(c)), "cut-off frequency g of joint 8 must be below the Nyquist frequency pi/period");
  c = paper_config();
  c.limits.angle_min_rad[3] = 0.5f;
  EXPECT_EQ(text(*validate(c)), "angle range of joint 4 must have its minimum below its maximum");
  c = paper_config();
  c.limits.angle_tolerance_rad = -0.01f;
  EXPECT_EQ(text(*validate(c)), "angle range tolerance must not be negative");
  c = paper_config();
  c.theta3_hold_rad = 3.0f;
  EXPECT_EQ(text(*validate(c)), "theta3 hold angle of joint 3 must lie within the joint's angle range");
  c = paper_config();
  c.leader.friction[0] = -0.05f;
  EXPECT_EQ(text(*validate(c)), "leader friction D of joint 1 must not be negative");
}

TEST(ControllerConfig, ConfiguringAControllerReportsTheErrorAndKeepsThePreviousConfiguration) {
  BilateralController controller;
  ASSERT_FALSE(controller.configure(paper_config()).has_value());
  ControllerConfig c = paper_config();
  c.gains.kd[1] = 0.0f;
  const auto error = controller.configure(c);
  ASSERT_TRUE(error.has_value());
  EXPECT_EQ(error->parameter, ConfigParameter::kd);
  EXPECT_EQ(error->index, 2);
  EXPECT_TRUE(controller.configured());
  EXPECT_EQ(controller.config().gains.kd[1], 28.0f);
}

TEST(ControllerConfig, AnUnconfiguredControllerCommandsNoTorque) {
  BilateralController controller;
  EXPECT_FALSE(controller.configured());
  PerJoint<float> theta{};
  theta.fill(0.5f);
  const auto& step = controller.tick(theta, PerJoint<float>{});
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_EQ(step.leader.tau_motor[i], 0.0f);
    EXPECT_EQ(step.follower.tau_motor[i], 0.0f);
  }
}

TEST(ControllerConfig, DescribeTruncatesToTheBuffer) {
  char small[10];
  const std::size_t n = describe(ConfigError{ConfigParameter::kp, 1, ConfigProblem::negative}, small);
  EXPECT_EQ(n, 9u);
  EXPECT_EQ(std::string(small), "position ");
}

}  // namespace

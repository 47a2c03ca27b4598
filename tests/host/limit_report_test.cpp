#include "turner/control/limit_report.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace turner;
using namespace turner::control;

TEST(LimitReport, ClipsTorqueToEachServosLimit) {
  const ControllerConfig c = paper_config();
  PerJoint<float> torque{};
  torque[1] = 12.0f;  // θ2's XM540 stalls at 10.6 N·m
  torque[4] = -5.0f;  // an XM430 at 4.1 N·m
  torque[0] = 1.0f;
  LimitReport report;
  const auto out = limit_torque(torque, PerJoint<float>{}, PerJoint<float>{}, c.limits, report);
  EXPECT_EQ(out[1], 10.6f);
  EXPECT_EQ(out[4], -4.1f);
  EXPECT_EQ(out[0], 1.0f);
  EXPECT_EQ(report.torque_saturated, 0b0001'0010);
  EXPECT_FALSE(report.faulted());
}

TEST(LimitReport, VelocityAndAngleFaults) {
  const ControllerConfig c = paper_config();
  PerJoint<float> theta{};
  PerJoint<float> omega{};
  omega[6] = 6.0f;  // above XM430's 4.8 rad/s
  theta[3] = 0.1f;  // θ4 ranges −159°…0°
  LimitReport report;
  limit_torque(PerJoint<float>{}, theta, omega, c.limits, report);
  EXPECT_EQ(report.over_velocity, 1u << 6);
  EXPECT_EQ(report.out_of_range, 1u << 3);
  EXPECT_TRUE(report.faulted());
}

TEST(LimitReport, AJointAtItsStopIsNoFaultOnePastTheToleranceIs) {
  const ControllerConfig c = paper_config();
  const float stop = c.limits.angle_min_rad[5];  // θ6 at −90°
  for (const float past : {0.0f, 0.0015f, 0.03f, 0.04f}) {
    PerJoint<float> theta{};
    theta[5] = stop - past;
    LimitReport report;
    limit_torque(PerJoint<float>{}, theta, PerJoint<float>{}, c.limits, report);
    EXPECT_EQ(report.out_of_range != 0, past > c.limits.angle_tolerance_rad) << past;
  }
  EXPECT_TRUE(c.limits.out_of_range(5, NAN));
}

TEST(LimitReport, NonFiniteTorqueBecomesZeroAndIsReported) {
  const ControllerConfig c = paper_config();
  PerJoint<float> torque{};
  torque[2] = NAN;
  PerJoint<float> omega{};
  omega[7] = INFINITY;
  LimitReport report;
  const auto out = limit_torque(torque, PerJoint<float>{}, omega, c.limits, report);
  EXPECT_EQ(out[2], 0.0f);
  EXPECT_EQ(out[7], 0.0f);
  EXPECT_EQ(report.not_finite, (1u << 2) | (1u << 7));
  EXPECT_TRUE(report.faulted());
}

}  // namespace

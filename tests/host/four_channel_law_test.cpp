#include "turner/control/four_channel_law.hpp"

#include <gtest/gtest.h>

namespace {

using namespace turner;
using namespace turner::control;

TEST(FourChannelLaw, MatchesEquations3And4JointByJoint) {
  const ControllerConfig c = paper_config();
  ArmResponse l{}, f{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    l.theta[i] = 0.1f * static_cast<float>(i + 1);
    f.theta[i] = -0.05f * static_cast<float>(i);
    l.omega[i] = 0.3f;
    f.omega[i] = -0.2f * static_cast<float>(i);
    l.tau[i] = 0.02f * static_cast<float>(i);
    f.tau[i] = -0.5f + 0.1f * static_cast<float>(i);
  }
  const auto refs = four_channel_references(c.gains, c.leader.inertia, c.follower.inertia, l, f, 0.0f);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (i == joint(3)) continue;
    const double J = c.leader.inertia[i];
    const double position =
        J / 2 * (c.gains.kp[i] * (l.theta[i] - f.theta[i]) + c.gains.kd[i] * (l.omega[i] - f.omega[i]));
    const double force = c.gains.kf[i] / 2 * (f.tau[i] + l.tau[i]);
    EXPECT_NEAR(refs.leader[i], -position - force, 1e-6) << "eq. (3), theta" << i + 1;
    EXPECT_NEAR(refs.follower[i], position - force, 1e-6) << "eq. (4), theta" << i + 1;
  }
}

TEST(FourChannelLaw, Theta3IsHeldByPositionControlOnEachArm) {
  const ControllerConfig c = paper_config();
  ArmResponse l{}, f{};
  l.theta[joint(3)] = 0.1f;
  f.theta[joint(3)] = -0.2f;
  f.omega[joint(3)] = 0.5f;
  l.tau[joint(3)] = 5.0f;  // forces play no part in θ3
  const auto refs = four_channel_references(c.gains, c.leader.inertia, c.follower.inertia, l, f, 0.0f);
  EXPECT_NEAR(refs.leader[joint(3)], 0.012 * 961.0 * -0.1, 1e-6);
  EXPECT_NEAR(refs.follower[joint(3)], 0.012 * (961.0 * 0.2 - 62.0 * 0.5), 1e-6);
}

TEST(FourChannelLaw, SumDrivesForcesDifferenceDrivesPositions) {
  // τ_l + τ_f only sees the force error, τ_f − τ_l only the position error.
  const ControllerConfig c = paper_config();
  ArmResponse l{}, f{};
  l.theta[0] = 0.2f;
  l.tau[0] = 0.4f;
  f.tau[0] = 0.1f;
  const auto refs = four_channel_references(c.gains, c.leader.inertia, c.follower.inertia, l, f, 0.0f);
  EXPECT_NEAR(refs.leader[0] + refs.follower[0], -0.7 * 0.5, 1e-6);
  EXPECT_NEAR(refs.follower[0] - refs.leader[0], 0.012 * 256.0 * 0.2, 1e-6);
}

TEST(FourChannelLaw, FollowerReferenceIsEquation4WithACommandedLeader) {
  const ControllerConfig c = paper_config();
  ArmResponse command{}, f{};
  command.theta[5] = 0.3f;
  command.omega[5] = 1.0f;
  command.tau[5] = -0.2f;
  f.tau[5] = 0.05f;
  const auto bilateral = four_channel_references(c.gains, c.leader.inertia, c.follower.inertia, command, f, 0.0f);
  const auto alone = follower_reference(c.gains, c.follower.inertia, command, f, 0.0f);
  for (std::size_t i = 0; i < kJointCount; ++i) EXPECT_EQ(alone[i], bilateral.follower[i]);
}

}  // namespace

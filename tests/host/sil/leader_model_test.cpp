// The leader arm is a MuJoCo model of its own beside the world's: what it does never reaches
// the follower or the scene, and autonomous operation can leave it out altogether.
#include <gtest/gtest.h>

#include "turner/sil/operator.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/world.hpp"

namespace {

using namespace turner::sil;
using turner::PerJoint;

constexpr PerJoint<double> kAway{0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, kGripperClosed_rad};

void step(World& world, double seconds, const PerJoint<double>& hand) {
  for (int k = 0; k < static_cast<int>(seconds / World::kTimestep_s); ++k) world.step({}, {}, hand);
}

TEST(SilLeader, WhatTheLeaderDoesNeverReachesTheFollowerOrTheObject) {
  World a(object_spec(ObjectKind::pancake, 0.030));
  World b(object_spec(ObjectKind::pancake, 0.030));
  a.reset(kAway, kAway, grid_position(GridPosition::center), 0.0);
  b.reset(kAway, kAway, grid_position(GridPosition::center), 0.0);
  PerJoint<double> hand{};
  hand[1] = 2.0;  // a hand on one leader only
  step(a, 0.5, hand);
  step(b, 0.5, {});
  EXPECT_NE(a.angles(ArmSide::leader), b.angles(ArmSide::leader));
  EXPECT_EQ(a.angles(ArmSide::follower), b.angles(ArmSide::follower));
  EXPECT_EQ(a.object_pose().x_m, b.object_pose().x_m);
  EXPECT_EQ(a.object_pose().z_m, b.object_pose().z_m);
}

TEST(SilLeader, ARemovedLeaderStaysWhereTheResetPutItUntilTheNextReset) {
  World world(object_spec(ObjectKind::pancake, 0.030));
  world.reset(kAway, kAway, grid_position(GridPosition::center), 0.0);
  world.remove_leader();
  step(world, 0.3, {});
  EXPECT_EQ(world.angles(ArmSide::leader), kAway);
  EXPECT_NE(world.angles(ArmSide::follower), kAway);  // unpowered, the follower sags
  world.reset(kAway, kAway, grid_position(GridPosition::center), 0.0);
  step(world, 0.3, {});
  EXPECT_NE(world.angles(ArmSide::leader), kAway);
}

}  // namespace

// Where an object ended a trial, as the failure analysis of the survey and the self-supervised
// report tells it: from the simulation, wherever the object was left.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include "../support/held_arms.hpp"
#include "turner/sil/object_end.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/world.hpp"

namespace {

using namespace turner::sil;
using turner::PerJoint;

// Lifts the object out of the world where it lies and drops it, level, at (x, y, z).
void put_object(World& world, double x_m, double y_m, double z_m) {
  const int joint = mj_name2id(world.model(), mjOBJ_JOINT, "object");
  ASSERT_GE(joint, 0);
  double* q = world.data()->qpos + world.model()->jnt_qposadr[joint];
  q[0] = x_m;
  q[1] = y_m;
  q[2] = z_m;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  double* v = world.data()->qvel + world.model()->jnt_dofadr[joint];
  for (int i = 0; i < 6; ++i) v[i] = 0.0;
}

class ObjectEnd : public ::testing::Test {
 protected:
  ObjectEnd() : world_(object_spec(ObjectKind::pancake, 0.030)) {
    world_.reset(upright_, upright_, grid_position(GridPosition::center), 0.0);
  }
  void settle() { turner::testing::step_with_arms_held(world_, upright_, 1.0); }

  const PerJoint<double> upright_{};
  World world_;
};

TEST_F(ObjectEnd, AnObjectLeftWhereItWasPlacedEndedOnThePlate) {
  settle();
  EXPECT_EQ(object_end(world_), "plate");
}

TEST_F(ObjectEnd, AnObjectLyingOnTheTrayEndedThere) {
  put_object(world_, Tray::kCenterX_m, Tray::kCenterY_m, Tray::kSurfaceZ_m + 0.01);
  settle();
  EXPECT_EQ(object_end(world_), "tray");
}

TEST_F(ObjectEnd, AnObjectOnTheTableBesideBothWasDropped) {
  put_object(world_, 0.05, 0.45, 0.02);
  settle();
  EXPECT_EQ(object_end(world_), "dropped");
}

TEST(ObjectEndNames, EachEndHasADescriptionForTheReportsAndNoOtherNameHas) {
  for (const char* end : {"tray", "plate", "turner", "dropped", "unstable"}) {
    EXPECT_TRUE(describe_object_end(end).has_value()) << end;
  }
  EXPECT_FALSE(describe_object_end("floor").has_value());
  EXPECT_FALSE(describe_object_end("").has_value());
}

}  // namespace

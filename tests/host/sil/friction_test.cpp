// Friction in the SIL world, whichever way the slope runs. The put tilts the turner toward
// the tray, diagonally across the world's axes; a friction cone approximated by a pyramid
// holds only μ/√2 along its diagonals, and there a pancake would slide off a blade tilted
// well within its friction angle.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <cmath>

#include "../support/held_arms.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/world.hpp"

namespace {

using namespace turner::sil;
using turner::PerJoint;

// How far a pancake resting on the hot plate slides in 1 s once gravity leans by `slope`
// toward `heading` (the same as tilting the plate, without moving anything else). The arms
// stand upright, held by stiff joint PD loops.
double slide_on_slope(double slope_rad, double heading_rad) {
  World world(object_spec(ObjectKind::pancake, 0.030));
  const PerJoint<double> upright{};
  world.reset(upright, upright, grid_position(GridPosition::center), 0.0);
  turner::testing::step_with_arms_held(world, upright, 0.5);  // settle flat
  const ObjectPose before = world.object_pose();
  mjModel* m = world.model();
  m->opt.gravity[0] = 9.81 * std::sin(slope_rad) * std::cos(heading_rad);
  m->opt.gravity[1] = 9.81 * std::sin(slope_rad) * std::sin(heading_rad);
  m->opt.gravity[2] = -9.81 * std::cos(slope_rad);
  turner::testing::step_with_arms_held(world, upright, 1.0);
  const ObjectPose after = world.object_pose();
  return std::hypot(after.x_m - before.x_m, after.y_m - before.y_m);
}

TEST(SilWorld, APancakeHoldsOnASlopeWithinItsFrictionAngleWhicheverWayItRuns) {
  const double mu = object_spec(ObjectKind::pancake, 0.030).friction;
  const double slope = 0.8 * std::atan(mu);  // 0.2 rad for μ = 0.25: the put's tilt
  for (const double heading : {0.0, 0.785, -0.69, 2.36}) {
    EXPECT_LT(slide_on_slope(slope, heading), 2e-3) << "slope heading " << heading << " rad";
  }
}

TEST(SilWorld, APancakeSlidesOnASlopeSteeperThanItsFrictionAngle) {
  const double mu = object_spec(ObjectKind::pancake, 0.030).friction;
  EXPECT_GT(slide_on_slope(1.3 * std::atan(mu), 0.785), 0.02);
}

}  // namespace

// The SIL servos against their data sheets (XM430-W350, XM540-W270 at 12 V): the goal
// current in 2.69 mA steps, the stall torque, and the torque–speed line that no joint
// driven by its own motor can pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "turner/hal/dynamixel/servo_config.hpp"
#include "turner/robot/crane_x7.hpp"
#include "turner/sil/servo.hpp"
#include "turner/sil/world.hpp"

namespace {

using namespace turner::sil;
using turner::PerJoint;

TEST(TorqueSpeedLine, FullTorqueAtRestNoneAtTheNoLoadSpeedInTheDirectionOfMotion) {
  const double limit = 4.1, w0 = 4.817;
  EXPECT_DOUBLE_EQ(torque_speed_bound(10.0, 0.0, limit, w0), limit);
  EXPECT_DOUBLE_EQ(torque_speed_bound(-10.0, 0.0, limit, w0), -limit);
  EXPECT_NEAR(torque_speed_bound(10.0, 0.5 * w0, limit, w0), 0.5 * limit, 1e-12);
  EXPECT_NEAR(torque_speed_bound(10.0, w0, limit, w0), 0.0, 1e-12);
  // Against the motion the current limit holds, whatever the speed.
  EXPECT_DOUBLE_EQ(torque_speed_bound(-10.0, 0.5 * w0, limit, w0), -limit);
  EXPECT_DOUBLE_EQ(torque_speed_bound(10.0, -2.0 * w0, limit, w0), limit);
  // Driven past its no-load speed, the motor brakes even when asked for nothing.
  EXPECT_LT(torque_speed_bound(0.0, 1.2 * w0, limit, w0), 0.0);
  EXPECT_GT(torque_speed_bound(0.0, -1.2 * w0, limit, w0), 0.0);
  // A command inside the bound passes unchanged; without a line only the limit acts.
  EXPECT_DOUBLE_EQ(torque_speed_bound(1.0, 0.5 * w0, limit, w0), 1.0);
  EXPECT_DOUBLE_EQ(torque_speed_bound(10.0, 100.0, limit, 0.0), limit);
}

TEST(SilServos, TheCraneX7ServosCarryTheirDataSheets) {
  const ServoParameters p = crane_x7_servos();
  const turner::hal::dynamixel::ArmServoConfig dxl = turner::hal::dynamixel::crane_x7_servos();
  for (std::size_t i = 0; i < turner::kJointCount; ++i) {
    EXPECT_DOUBLE_EQ(p.torque_limit[i], turner::crane_x7::kStallTorque[i]) << i;
    EXPECT_DOUBLE_EQ(p.no_load_speed[i], turner::crane_x7::kNoLoadSpeed_rad_s[i]) << i;
    EXPECT_NEAR(p.torque_step[i], static_cast<double>(dxl.joints[i].torque_constant_Nm_per_A) * 2.69e-3, 1e-6) << i;
  }
  EXPECT_NEAR(p.no_load_speed[1], 30.0 * 2.0 * M_PI / 60.0, 1e-5);  // θ2: XM540-W270
  EXPECT_NEAR(p.no_load_speed[0], 46.0 * 2.0 * M_PI / 60.0, 1e-5);  // XM430-W350
  const ServoParameters ideal = ideal_servos();
  for (std::size_t i = 0; i < turner::kJointCount; ++i) {
    EXPECT_EQ(ideal.torque_step[i], 0.0);
    EXPECT_EQ(ideal.no_load_speed[i], 0.0);
  }
}

TEST(SilServos, AGoalCurrentActsInStepsAPeriodLaterWithinTheLine) {
  ServoBank bank(crane_x7_servos());
  const double step = crane_x7_servos().torque_step[0];
  PerJoint<float> command{};
  command[0] = static_cast<float>(2.4 * step);  // rounds to 2 steps
  command[1] = 50.0f;                           // beyond the stall torque
  bank.command(command);
  const PerJoint<double> at_rest{};
  EXPECT_EQ(bank.applied(at_rest)[0], 0.0);  // the bus delay: nothing yet
  bank.advance();
  EXPECT_NEAR(bank.applied(at_rest)[0], 2.0 * step, 1e-12);
  EXPECT_NEAR(bank.applied(at_rest)[1], 10.6, 1e-6);
  PerJoint<double> moving{};
  moving[1] = 0.75 * turner::crane_x7::kNoLoadSpeed_rad_s[1];
  EXPECT_NEAR(bank.applied(moving)[1], 0.25 * 10.6, 1e-5);
}

// The wrist's roll (θ7, an XM430-W350 turning little inertia) under full torque: the ideal
// servo spins it past the no-load speed, the SIL servo does not.
double top_speed(const ServoParameters& servos) {
  World world(object_spec(ObjectKind::pancake, 0.030));
  const PerJoint<double> pose{};
  world.reset(pose, pose, grid_position(GridPosition::center), 0.0);
  ServoBank bank(servos);
  double top = 0.0;
  for (int k = 0; k < 500; ++k) {
    const PerJoint<double> q = world.angles(ArmSide::follower);
    PerJoint<float> command{};
    for (std::size_t i = 0; i < turner::kJointCount; ++i) command[i] = static_cast<float>(40.0 * (pose[i] - q[i]));
    command[6] = 4.1f;
    bank.command(command);
    bank.advance();
    const PerJoint<double> omega = world.velocities(ArmSide::follower);
    top = std::max(top, omega[6]);
    world.step(bank.applied(omega), bank.applied(omega), PerJoint<double>{});
  }
  return top;
}

TEST(SilServoWorld, NoJointOutrunsItsNoLoadSpeedOnItsOwnMotor) {
  const double w0 = turner::crane_x7::kNoLoadSpeed_rad_s[6];
  EXPECT_GT(top_speed(ideal_servos()), 1.5 * w0);
  const double faithful = top_speed(crane_x7_servos());
  EXPECT_LT(faithful, w0);
  EXPECT_GT(faithful, 0.9 * w0);
}

}  // namespace

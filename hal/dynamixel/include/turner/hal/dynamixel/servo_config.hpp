// How one arm's joints map onto its Dynamixel servos, and the conversions between the
// servos' units and the firmware's (rad, rad/s, N·m).
//
// The torque constant is a parameter because published figures disagree by 25–50 %
// (DESIGN.md §3): the spec sheets' stall torque over stall current at 12 V gives 1.78 N·m/A
// for the XM430-W350 and 2.41 N·m/A for the XM540-W270, which is what crane_x7_servos() uses.
#pragma once

#include <cstdint>

#include "turner/hal/dynamixel/control_table.hpp"
#include "turner/robot/joints.hpp"

namespace turner::hal::dynamixel {

struct JointServo {
  std::uint8_t id = 0;
  ServoModel model = ServoModel::xm430_w350;
  float torque_constant_Nm_per_A = 1.78f;
  // +1 when the servo counts the joint's positive direction up, −1 when it was mounted the
  // other way round.
  float direction = 1.0f;
  std::uint16_t current_limit = 0;  // [2.69 mA], written at setup and clamped to on every write
};

struct ArmServoConfig {
  PerJoint<JointServo> joints{};
  std::uint8_t return_delay_2us = 0;  // 0: answer at once (the factory 250 is 500 µs a servo)
  // The servos stop on their own after this long without an instruction [20 ms units]: the
  // last line of defence when the controller itself dies.
  std::uint8_t watchdog_20ms = 5;
  // How long a setup instruction waits for its reply, and how often it is tried: generous,
  // since setup runs once before the loop (a servo answers in about 0.1 ms; a slow link, an
  // emulator or QEMU's UART model, takes milliseconds).
  std::uint32_t reply_timeout_us = 20000;
  std::uint8_t attempts = 3;
  std::uint32_t baud = 3'000'000;
};

// The CRANE-X7: θ1…θ7 on IDs 2…8, the gripper on ID 9; θ2 is the XM540-W270. The current
// limits are the stall torques at the torque constants, within each model's maximum.
ArmServoConfig crane_x7_servos();

// Conversions, one joint at a time.
float angle_from_counts(const JointServo& s, std::int32_t counts);
std::int32_t counts_from_angle(const JointServo& s, float theta);
float velocity_from_units(const JointServo& s, std::int32_t units);
float torque_from_current_units(const JointServo& s, std::int16_t units);
// The goal current for a torque: rounded to the nearest 2.69 mA, within ±current_limit; a
// non-finite torque gives 0.
std::int16_t current_units_from_torque(const JointServo& s, float tau);

}  // namespace turner::hal::dynamixel

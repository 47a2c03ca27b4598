// One arm's driver against emulated servos over an in-memory byte link: the setup puts
// every servo in current mode with its limits and watchdog, a period converts the servos'
// units to radians and torques to goal currents, and every failing servo is named: wrong
// model, silent, late, garbled, hardware error (with its Hardware Error Status read back),
// refused instruction.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <vector>

#include "turner/hal/dynamixel/arm_servos.hpp"
#include "turner/hal/dynamixel/bus_budget.hpp"
#include "turner/hal/dynamixel/emulated_servos.hpp"

namespace turner::hal::dynamixel {
namespace {

// The driver's end of a bus whose other end is the emulated servos.
struct MemoryPort {
  std::deque<std::uint8_t> in;
  std::vector<std::uint8_t> out;
  std::size_t take_at_most = 1'000'000;  // bytes a write accepts, to mimic a one-byte UART
  std::size_t read(std::span<std::uint8_t> buffer) {
    std::size_t n = 0;
    while (n < buffer.size() && !in.empty()) {
      buffer[n++] = in.front();
      in.pop_front();
    }
    return n;
  }
  std::size_t write(std::span<const std::uint8_t> bytes) {
    const std::size_t n = std::min(bytes.size(), take_at_most);
    out.insert(out.end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }
};
static_assert(ByteLink<MemoryPort>);

struct Bench {
  ArmServoConfig config = crane_x7_servos();
  MemoryPort port;
  hal::dynamixel::EmulatedServos servos{config};
  ArmServos<MemoryPort> arm{port, config, 1};
  std::uint32_t now_us = 0;

  // What the driver sent goes to the servos; their replies are taken, not yet delivered.
  std::vector<std::uint8_t> send_to_servos() {
    servos.receive(port.out);
    port.out.clear();
    return take_replies();
  }
  std::vector<std::uint8_t> take_replies() {
    std::vector<std::uint8_t> replies(servos.outbox().begin(), servos.outbox().end());
    servos.clear_outbox();
    return replies;
  }
  void deliver(const std::vector<std::uint8_t>& bytes) { port.in.insert(port.in.end(), bytes.begin(), bytes.end()); }
  // Moves what the driver sent to the servos and their replies back.
  void exchange() { deliver(send_to_servos()); }
  // A Sync Read of the servos at rest; their replies, not yet delivered.
  std::vector<std::uint8_t> request_at_rest() {
    servos.set_present(PerJoint<float>{}, PerJoint<float>{}, PerJoint<float>{});
    arm.request(now_us);
    return send_to_servos();
  }
  SetupState run_setup() {
    for (int k = 0; k < 2000; ++k) {
      const SetupState s = arm.setup(now_us);
      if (s != SetupState::in_progress) return s;
      exchange();
      now_us += 100;
    }
    return SetupState::in_progress;
  }
  // One period: state in, Sync Read, replies, angles out, torques in.
  bool period(PerJoint<float>& angles, const PerJoint<float>& torque, const PerJoint<float>& theta) {
    servos.set_present(theta, PerJoint<float>{}, PerJoint<float>{});
    arm.request(now_us);
    exchange();
    now_us += 300;
    arm.poll(now_us);
    const bool read = arm.read_angles(angles);
    if (read) arm.write_torques(torque);
    exchange();
    now_us += 1700;
    return read;
  }
};

TEST(DynamixelArm, SetupPutsEveryServoInCurrentModeWithItsLimitsAndWatchdog) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done) << static_cast<int>(b.arm.fault().kind);
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_TRUE(b.servos.torque_enabled(i));
    EXPECT_EQ(b.servos.operating_mode(i), kCurrentControlMode);
    EXPECT_EQ(b.servos.current_limit(i), b.config.joints[i].current_limit);
    EXPECT_EQ(b.servos.return_delay(i), 0);
    EXPECT_EQ(b.servos.watchdog(i), 5);
  }
  // The stall torques at the spec sheets' torque constants.
  EXPECT_EQ(b.config.joints[joint(2)].current_limit, 1635);
  EXPECT_EQ(b.config.joints[joint(1)].current_limit, 855);
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::none);
}

TEST(DynamixelArm, SetupRefusesAServoOfTheWrongModel) {
  Bench b;
  b.servos.set_model_number(joint(2), 1020);  // an XM430 where the XM540 belongs
  ASSERT_EQ(b.run_setup(), SetupState::failed);
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::wrong_model);
  EXPECT_EQ(b.arm.fault().servo_id, 3);
  EXPECT_EQ(b.arm.fault().joint, 2);
  EXPECT_EQ(b.arm.fault().code, 102);
}

TEST(DynamixelArm, SetupNamesAServoThatNeverAnswers) {
  Bench b;
  b.servos.set_silent(joint(5), true);
  ASSERT_EQ(b.run_setup(), SetupState::failed);
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::silent);
  EXPECT_EQ(b.arm.fault().servo_id, 6);
  EXPECT_GE(b.now_us, 3u * b.config.reply_timeout_us) << "tried three times";
}

TEST(DynamixelArm, SetupSurvivesAPortThatTakesOneByteAtATime) {
  Bench b;
  b.port.take_at_most = 1;
  ASSERT_EQ(b.run_setup(), SetupState::done);
}

TEST(DynamixelArm, APeriodConvertsUnitsBothWays) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  const PerJoint<float> theta = {0.5f, -0.25f, 1.0f, -2.0f, 0.0f, 0.7f, -1.5f, 0.3f};
  PerJoint<float> tau{};
  tau[joint(2)] = 3.0f;   // XM540: 3 / 2.409 / 0.00269 = 463 units
  tau[joint(1)] = -1.0f;  // XM430: −1 / 1.783 / 0.00269 = −209 units
  tau[joint(4)] = 50.0f;  // beyond the current limit: clamped
  PerJoint<float> angles{};
  ASSERT_TRUE(b.period(angles, tau, theta));
  for (std::size_t i = 0; i < kJointCount; ++i) {
    EXPECT_NEAR(angles[i], theta[i], 0.5 * 2.0 * M_PI / 4096 + 1e-6) << "joint " << i + 1;
  }
  const PerJoint<float> driven = b.servos.goal_torque();
  EXPECT_NEAR(driven[joint(2)], 3.0f, 0.007f);
  EXPECT_NEAR(driven[joint(1)], -1.0f, 0.005f);
  EXPECT_NEAR(driven[joint(4)], 4.1f, 0.01f) << "the stall torque";
  EXPECT_EQ(b.arm.timing().cycles, 1u);
  EXPECT_EQ(b.arm.timing().bytes_in, 8u * 21u);
  EXPECT_EQ(b.arm.timing().bytes_out, 22u + 38u);
}

TEST(DynamixelArm, ASilentServoIsNamedAndClearsWhenItAnswersAgain) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  PerJoint<float> angles{};
  b.servos.set_silent(joint(6), true);
  EXPECT_FALSE(b.period(angles, {}, {}));
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::silent);
  EXPECT_EQ(b.arm.fault().servo_id, 7);
  EXPECT_EQ(b.arm.fault().arm, 1);
  b.servos.set_silent(joint(6), false);
  EXPECT_TRUE(b.period(angles, {}, {}));
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::none);
}

TEST(DynamixelArm, AReplyAfterItsPeriodIsLate) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  PerJoint<float> angles{};
  b.servos.set_late(joint(3), true);
  EXPECT_FALSE(b.period(angles, {}, {}));
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::silent) << "at the deadline it is merely missing";
  b.servos.release_late();
  b.exchange();
  b.arm.poll(b.now_us);
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::late);
  EXPECT_EQ(b.arm.fault().servo_id, 4);
}

TEST(DynamixelArm, AGarbledReplyIsABadReply) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  std::vector<std::uint8_t> replies = b.request_at_rest();
  replies[10] ^= 0x40;  // inside the first status packet
  b.deliver(replies);
  b.arm.poll(b.now_us);
  PerJoint<float> angles{};
  EXPECT_FALSE(b.arm.read_angles(angles));
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::bad_reply);
  EXPECT_EQ(b.arm.fault().servo_id, 2);
  EXPECT_EQ(b.arm.fault().code, 1);
  EXPECT_EQ(b.arm.timing().bad_packets, 1u);
}

TEST(DynamixelArm, AHardwareErrorIsReadBackAndStaysUntilCleared) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  PerJoint<float> angles{};
  b.servos.raise_hardware_error(joint(4), 0x20);  // overload
  EXPECT_TRUE(b.period(angles, {}, {})) << "the servo still reports its position";
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::hardware_error);
  EXPECT_EQ(b.arm.fault().servo_id, 5);
  EXPECT_EQ(b.arm.fault().code, 0) << "not read yet";
  EXPECT_TRUE(b.period(angles, {}, {}));
  EXPECT_EQ(b.arm.fault().code, 0x20) << "read from Hardware Error Status in the next period";
  EXPECT_EQ(b.servos.goal_torque()[joint(4)], 0.0f) << "the servo shut its torque off";
  EXPECT_TRUE(b.period(angles, {}, {}));
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::hardware_error) << "latched";
  char text[200];
  wire::describe(b.arm.fault(), text);
  EXPECT_NE(std::string(text).find("overload"), std::string::npos) << text;
  b.arm.clear_fault();
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::none);
}

TEST(DynamixelArm, RepliesFromOtherIdsAreIgnored) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  const std::vector<std::uint8_t> replies = b.request_at_rest();
  // A stranger's status on the bus before the arm's own.
  std::vector<std::uint8_t> stranger(packet_capacity(11));
  const std::uint8_t params[11] = {0, 1, 0, 0, 0, 0, 0, 0, 8, 0, 0};
  stranger.resize(encode(42, Instruction::status, params, stranger));
  b.deliver(stranger);
  b.deliver(replies);
  b.arm.poll(b.now_us);
  PerJoint<float> angles{};
  EXPECT_TRUE(b.arm.read_angles(angles));
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::none);
}

TEST(DynamixelArm, AnInstructionErrorIsNamed) {
  Bench b;
  ASSERT_EQ(b.run_setup(), SetupState::done);
  // A Sync Read beyond the control table: every servo answers with an access error.
  const std::uint8_t p[12] = {0x90, 0x00, 0x10, 0x00, 2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<std::uint8_t> bad(packet_capacity(12));
  bad.resize(encode(kBroadcastId, Instruction::sync_read, p, bad));
  b.servos.receive(bad);
  b.deliver(b.take_replies());
  b.arm.poll(b.now_us);
  EXPECT_EQ(b.arm.fault().kind, wire::JointFaultKind::instruction_error);
  EXPECT_EQ(b.arm.fault().code, 7);
}

// The budget of one period at the CRANE-X7's 3 Mbit/s: 22 + 38 bytes out, 8 × 21 back.
TEST(DynamixelBudget, OnePeriodOfEightServosAt3Mbit) {
  const BusBudget b = bus_budget(8, 3'000'000, 0);
  EXPECT_EQ(b.bytes_out, 60u);
  EXPECT_EQ(b.bytes_in, 168u);
  EXPECT_EQ(b.wire_us, 760u);
  // The factory Return Delay Time (500 µs a servo) alone would take 4 ms: why setup sets 0.
  EXPECT_EQ(bus_budget(8, 3'000'000, 500).total_us(), 4760u);
  // Both arms on one bus would still fit 2 ms on the wire, with under 30 % left for the
  // host's turnaround and the adapter's latency: why each arm gets its own bus.
  EXPECT_EQ(bus_budget(16, 3'000'000, 0).wire_us, 1427u);
}

}  // namespace
}  // namespace turner::hal::dynamixel

// The firmware through its Dynamixel driver against emulated servos over pseudo-terminals:
// a four-channel demonstration and an autonomous trial give what they give through the SIL
// joint bus, and a servo that goes silent, answers late or reports a hardware error puts
// the firmware in SAFE within a stated number of periods, the servo and error in its status.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/holding_model.hpp"
#include "turner/firmware/application.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/hal/sil/packet_pipe.hpp"
#include "turner/sil/autonomous_trial.hpp"
#include "turner/sil/demonstration_set.hpp"
#include "turner/sil/dynamixel_rig.hpp"
#include "turner/sil/sil_config.hpp"
#include "turner/wire/messages.hpp"

namespace turner {
namespace {

using sil::DynamixelRig;

sil::DemonstrationSpec demonstration(sil::GridPosition where, double T, double mass_kg) {
  for (const sil::DemonstrationCondition& c : sil::paper_demonstration_set()) {
    if (c.position == where && c.commanded_T_s == T && c.object.mass_kg == mass_kg && c.trial == 1) {
      return sil::to_spec(c, 1);
    }
  }
  throw std::logic_error("no such demonstration");
}

// The same demonstration, same seed, once through the SIL joint bus and once through the
// driver, the pty and the emulated servos. The only difference in what the controller gets
// and gives is the servos' 2.69 mA current resolution.
TEST(DynamixelRig, ADemonstrationMatchesTheSilJointBus) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), true);
  const sil::DemonstrationSpec spec = demonstration(sil::GridPosition::upper_left, 8.0, 0.03);
  const sil::DemonstrationOutcome direct_outcome = session.demonstrate(spec);
  DynamixelRig rig(session.world(), sil::crane_x7_servos());
  rig.connect();
  const sil::DemonstrationOutcome over_bus_outcome = session.demonstrate(spec, rig);
  EXPECT_EQ(direct_outcome.final_mode, wire::Mode::teleop);
  EXPECT_EQ(over_bus_outcome.final_mode, wire::Mode::teleop) << wire::safe_reason_text(over_bus_outcome.safe_reason);
  EXPECT_EQ(over_bus_outcome.joint_fault.kind, wire::JointFaultKind::none);
  const dataset::Episode& direct = direct_outcome.episode;
  const dataset::Episode& over_bus = over_bus_outcome.episode;
  ASSERT_TRUE(direct.success);
  EXPECT_EQ(over_bus.success, direct.success);
  ASSERT_GT(over_bus.measured_completion_time_s, 0.0);
  EXPECT_NEAR(over_bus.measured_completion_time_s, direct.measured_completion_time_s, 0.02);
  ASSERT_EQ(over_bus.follower.size(), direct.follower.size());
  EXPECT_LT(sil::theta_rms_difference(over_bus.follower, direct.follower), 0.01) << "rad";
  EXPECT_EQ(rig.servos(hal::Arm::follower).sync_reads(), rig.servos(hal::Arm::follower).sync_writes());
  EXPECT_EQ(rig.servos(hal::Arm::follower).bad_packets(), 0u);
}

// An untrained network whose outputs lie around the SIL arms' resting pose: the trial holds
// the arm about there, through the firmware's autonomous mode.
std::vector<std::uint8_t> holding_model() {
  return testing::holding_int8_model(testing::ranges_around(testing::kSilHome, 0.02f), 3, "rig-test");
}

TEST(DynamixelRig, AnAutonomousTrialMatchesTheSilJointBus) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), true);
  const std::vector<std::uint8_t> blob = holding_model();
  sil::AutonomousSpec spec;
  spec.id = "rig";
  spec.position = {0.5, 0.0};
  spec.commanded_T_s = 3.0;
  sil::AutonomousOutcome direct, over_bus;
  {
    sil::AutonomousDevice device(session, sil::InferencePath::fixed_point);
    device.flash(blob);
    direct = device.run(spec);
  }
  {
    sil::AutonomousDevice device(session, sil::InferencePath::fixed_point, firmware::kEngineCapacity,
                                 sil::JointPath::dynamixel);
    device.flash(blob);
    over_bus = device.run(spec);
  }
  EXPECT_EQ(direct.final_mode, wire::Mode::autonomous);
  EXPECT_EQ(over_bus.final_mode, wire::Mode::autonomous) << wire::safe_reason_text(over_bus.safe_reason);
  EXPECT_EQ(over_bus.episode.success, direct.episode.success);
  EXPECT_EQ(over_bus.object_end, direct.object_end);
  ASSERT_EQ(over_bus.episode.follower.size(), direct.episode.follower.size());
  EXPECT_LT(sil::theta_rms_difference(over_bus.episode.follower, direct.episode.follower), 0.002) << "rad";
  EXPECT_EQ(over_bus.joint_fault.kind, wire::JointFaultKind::none);
  EXPECT_GT(over_bus.bus_cycle_us, 0u) << "the firmware measured its bus cycles";
  EXPECT_EQ(direct.bus_cycle_us, 0u);
}

// The device application over the rig, in idle (the follower held, the leader held), with
// the host side of the link in the test.
struct Device {
  using Store = firmware::ModelStore<hal::RamFlash, firmware::DeviceEngine>;
  using App = firmware::Application<DynamixelRig::Bus, hal::sil::PacketPipe, hal::RamFlash, hal::sil::ManualClock>;

  explicit Device(sil::SilSession& session)
      : rig(session.world(), sil::crane_x7_servos()),
        memory(firmware::kSlotCount * 64 * 1024, 0xFF),
        flash(memory, 4096),
        store(flash, 64 * 1024, engine, firmware::kEngineCapacity) {
    if (controller.configure(session.controller_config())) throw std::logic_error("controller refused");
    const PerJoint<double> rest{0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, 0.0};
    session.world().reset(rest, rest, sil::grid_position(sil::GridPosition::center), 0.0);
    rig.connect();
    app = std::make_unique<App>(rig.bus(), pipe, store, engine, clock, controller, wire::DeviceKind::sil);
    rig.begin_period();
    if (!app->start()) throw std::logic_error("the arms did not answer");
  }

  void tick() {
    ++clock.period;
    clock.us += firmware::kPeriod_us;
    rig.begin_period();
    app->tick();
    app->poll();
    rig.advance(0.002, [](double, const PerJoint<double>&, const PerJoint<double>&) { return PerJoint<double>{}; });
  }
  // Periods until SAFE, at most limit.
  int ticks_to_safe(int limit) {
    for (int k = 1; k <= limit; ++k) {
      tick();
      if (app->mode() == wire::Mode::safe) return k;
    }
    return -1;
  }
  wire::Status status() {
    pipe.to_device.push_back({1, static_cast<std::uint8_t>(wire::MessageType::status)});
    app->poll();
    const std::vector<std::uint8_t> reply = pipe.to_host.back();
    pipe.to_host.clear();
    const auto s = wire::decode_status(std::span<const std::uint8_t>(reply).subspan(1));
    if (!s) throw std::logic_error("no status");
    return *s;
  }

  DynamixelRig rig;
  std::vector<std::uint8_t> memory;
  hal::RamFlash flash;
  firmware::DeviceEngine engine;
  Store store;
  hal::sil::PacketPipe pipe;
  hal::sil::ManualClock clock;
  control::BilateralController controller;
  std::unique_ptr<App> app;
};

TEST(DynamixelRig, ASilentServoPutsTheFirmwareInSafeWithin10ms) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), false);
  Device d(session);
  for (int k = 0; k < 100; ++k) d.tick();
  ASSERT_EQ(d.app->mode(), wire::Mode::idle);
  d.rig.servos(hal::Arm::follower).set_silent(joint(4), true);
  EXPECT_EQ(d.ticks_to_safe(50), static_cast<int>(firmware::kSilentTicksToSafe));
  const wire::Status s = d.status();
  EXPECT_EQ(s.safe_reason, wire::SafeReason::joints_silent);
  EXPECT_EQ(s.joint_fault.kind, wire::JointFaultKind::silent);
  EXPECT_EQ(s.joint_fault.arm, 1);
  EXPECT_EQ(s.joint_fault.joint, 4);
  EXPECT_EQ(s.joint_fault.servo_id, 5);
}

// A busy host can make the other bus miss the very period in which the silence reaches SAFE:
// the status names the servo whose silence put the firmware there, not the one-period miss.
TEST(DynamixelRig, TheLongerSilenceIsNamedWhenTheOtherBusMissesThePeriodOfSafe) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), false);
  Device d(session);
  for (int k = 0; k < 100; ++k) d.tick();
  d.rig.servos(hal::Arm::follower).set_silent(joint(4), true);
  for (std::uint32_t k = 1; k < firmware::kSilentTicksToSafe; ++k) d.tick();
  ASSERT_EQ(d.app->mode(), wire::Mode::idle);
  d.rig.servos(hal::Arm::leader).set_silent(joint(1), true);
  d.tick();
  ASSERT_EQ(d.app->mode(), wire::Mode::safe);
  wire::Status s = d.status();
  EXPECT_EQ(s.safe_reason, wire::SafeReason::joints_silent);
  EXPECT_EQ(s.joint_fault.arm, 1) << "the leader's one missed period was named instead";
  EXPECT_EQ(s.joint_fault.joint, 4);
  d.rig.servos(hal::Arm::leader).set_silent(joint(1), false);
  d.tick();
  s = d.status();
  EXPECT_EQ(s.joint_fault.arm, 1);
  EXPECT_EQ(s.joint_fault.joint, 4);
}

TEST(DynamixelRig, ALateServoPutsTheFirmwareInSafeWithin10ms) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), false);
  Device d(session);
  for (int k = 0; k < 100; ++k) d.tick();
  d.rig.servos(hal::Arm::leader).set_late(joint(7), true);
  EXPECT_EQ(d.ticks_to_safe(50), static_cast<int>(firmware::kSilentTicksToSafe));
  const wire::Status s = d.status();
  EXPECT_EQ(s.safe_reason, wire::SafeReason::joints_silent);
  EXPECT_EQ(s.joint_fault.kind, wire::JointFaultKind::late);
  EXPECT_EQ(s.joint_fault.arm, 0);
  EXPECT_EQ(s.joint_fault.servo_id, 8);
}

TEST(DynamixelRig, AHardwareErrorPutsTheFirmwareInSafeAtTheNextPeriod) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), false);
  Device d(session);
  for (int k = 0; k < 100; ++k) d.tick();
  d.rig.servos(hal::Arm::follower).raise_hardware_error(joint(2), 0x04);  // overheating
  EXPECT_EQ(d.ticks_to_safe(50), 1);
  d.tick();  // the Hardware Error Status is read in the period after the alert
  const wire::Status s = d.status();
  EXPECT_EQ(s.safe_reason, wire::SafeReason::servo_fault);
  EXPECT_EQ(s.joint_fault.kind, wire::JointFaultKind::hardware_error);
  EXPECT_EQ(s.joint_fault.servo_id, 3);
  EXPECT_EQ(s.joint_fault.joint, 2);
  EXPECT_EQ(s.joint_fault.code, 0x04) << "the Hardware Error Status bits, read back";
  EXPECT_EQ(s.mode, wire::Mode::safe);
  // Idle leaves SAFE, but the servo still reports its error: SAFE again at the next period.
  d.pipe.to_device.push_back(
      {2, static_cast<std::uint8_t>(wire::MessageType::set_mode), static_cast<std::uint8_t>(wire::Mode::idle)});
  d.app->poll();
  d.pipe.to_host.clear();
  d.tick();
  EXPECT_EQ(d.app->mode(), wire::Mode::safe) << "the servo still reports its error";
}

}  // namespace
}  // namespace turner

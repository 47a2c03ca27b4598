// The SIL arms behind real Dynamixel buses: each arm's servos are emulated (hal::dynamixel::EmulatedServos)
// on the master end of a pseudo-terminal, and the firmware's Dynamixel driver talks to the
// slave end through a serial port, as it would to a U2D2. Every angle the firmware reads
// and every torque it sends crosses the pty as Protocol 2.0 packets.
//
// Lock-step, like the SIL joint bus: a period is begin_period() (the plant's state into the
// servos, the driver's Sync Read, the emulated replies, all delivered), the firmware's tick,
// then advance() (its Sync Write delivered, the goal currents through the servo model into
// the plant for one period, late replies released after the tick they missed). Each step
// waits until every byte one end wrote has arrived at the other, so the result does not
// depend on the machine's speed.
#pragma once

#include <cstdint>
#include <vector>

#include "turner/control/arm_response.hpp"
#include "turner/hal/dynamixel/dynamixel_joint_bus.hpp"
#include "turner/hal/dynamixel/emulated_servos.hpp"
#include "turner/hal/sil/pty_link.hpp"
#include "turner/hal/sil/serial_port_link.hpp"
#include "turner/sil/sil_joint_bus.hpp"

namespace turner::sil {

// The plant's state as the servos measure it.
PerJoint<float> as_float(const PerJoint<double>& v);

// How far two runs of the same trial drifted apart: the RMS of their joint-angle differences
// over all joints and the samples both have [rad]; 0 when they share none.
double theta_rms_difference(const std::vector<control::ArmResponse>& a, const std::vector<control::ArmResponse>& b);

class DynamixelRig {
 public:
  using Bus = hal::dynamixel::DynamixelJointBus<hal::sil::SerialPortLink>;

  DynamixelRig(World& world, const ServoParameters& servo_model,
               const hal::dynamixel::ArmServoConfig& servos = hal::dynamixel::crane_x7_servos());
  DynamixelRig(const DynamixelRig&) = delete;
  DynamixelRig& operator=(const DynamixelRig&) = delete;

  // Runs the driver's setup against the emulated servos. Throws std::runtime_error with the
  // driver's fault when it fails.
  void connect();

  [[nodiscard]] Bus& bus() { return bus_; }
  [[nodiscard]] hal::dynamixel::EmulatedServos& servos(hal::Arm arm) {
    return arm == hal::Arm::leader ? leader_servos_ : follower_servos_;
  }

  void begin_period();
  template <typename Hand>
  void advance(double period_s, Hand&& hand) {
    deliver_commands();
    plant_.advance(period_s, hand);
    release_late();
  }
  void reset() { plant_.reset(); }

  // The wall clock the driver times its cycles with [µs].
  [[nodiscard]] std::uint32_t now_us() const;

 private:
  struct End {
    hal::sil::PtyLink pty;            // the servos' side
    hal::sil::SerialPortLink port;    // the firmware's side
    std::uint64_t servo_read = 0;     // bytes the servos took from the pty
    std::uint64_t servo_written = 0;  // bytes the servos put into it
    explicit End(std::uint32_t baud);
  };

  void exchange(End& end, hal::dynamixel::EmulatedServos& servos);
  void settle_driver();
  void deliver_commands();
  void release_late();

  World& world_;
  SilJointBus plant_;
  End leader_end_;
  End follower_end_;
  hal::dynamixel::EmulatedServos leader_servos_;
  hal::dynamixel::EmulatedServos follower_servos_;
  Bus bus_;
};

}  // namespace turner::sil

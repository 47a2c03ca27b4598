// One arm's Dynamixel bus as its servos answer it: eight X-series control tables behind
// the Protocol 2.0 instructions the driver uses (Ping, Read, Write, Sync Read, Sync Write),
// with their present values taken from the SIL plant and their goal currents given back to
// it. The servos keep the rules that matter to a driver: EEPROM items (below 64) refuse
// writes while the torque is on (access error), a servo with a hardware error sets the
// alert bit in every status and drops its torque, a torque-off servo drives nothing,
// a broadcast gets no reply except to Sync Read.
//
// Faults to test the firmware against, per servo: silent (answers nothing), late (its
// replies are held until release_late(), i.e. after the period they were due in), and a
// hardware error (Hardware Error Status bits).
//
// The bus watchdog item is kept but not timed: the emulation runs in lock-step with the
// firmware, so there is no wall-clock gap for it to watch.
//
// Common-grade like the driver (no heap, fixed buffers: about 2.5 KB), so that the same
// servos answer the driver in the SIL rig, in the host tool's emulator process and in the
// on-target checks under QEMU.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "turner/hal/dynamixel/packet.hpp"
#include "turner/hal/dynamixel/servo_config.hpp"

namespace turner::hal::dynamixel {

class EmulatedServos {
 public:
  explicit EmulatedServos(const ArmServoConfig& arm);

  // The plant's state, written into each servo's present items before it answers.
  void set_present(const PerJoint<float>& theta, const PerJoint<float>& omega, const PerJoint<float>& torque);
  // Instruction bytes in; the replies they call for are appended to the outbox (what does
  // not fit is dropped and counted, as a bus would lose it).
  void receive(std::span<const std::uint8_t> bytes);
  [[nodiscard]] std::span<const std::uint8_t> outbox() const { return {outbox_.data(), outbox_size_}; }
  void clear_outbox() { outbox_size_ = 0; }
  // Held replies of late servos go to the outbox now.
  void release_late();

  // The torque each servo drives: goal current × torque constant; 0 with the torque off.
  [[nodiscard]] PerJoint<float> goal_torque() const;
  [[nodiscard]] bool torque_enabled(std::size_t joint_index) const;
  [[nodiscard]] std::uint8_t operating_mode(std::size_t joint_index) const;
  [[nodiscard]] std::uint16_t current_limit(std::size_t joint_index) const;
  [[nodiscard]] std::uint8_t return_delay(std::size_t joint_index) const;
  [[nodiscard]] std::uint8_t watchdog(std::size_t joint_index) const;

  void set_silent(std::size_t joint_index, bool silent);
  void set_late(std::size_t joint_index, bool late);
  void raise_hardware_error(std::size_t joint_index, std::uint8_t bits);
  // Pretend another model sits on this joint (what a swapped cable or ID looks like).
  void set_model_number(std::size_t joint_index, std::uint16_t model);

  [[nodiscard]] std::uint32_t sync_reads() const { return sync_reads_; }
  [[nodiscard]] std::uint32_t sync_writes() const { return sync_writes_; }
  [[nodiscard]] std::uint32_t bad_packets() const { return bad_packets_; }
  [[nodiscard]] std::uint32_t dropped_bytes() const { return dropped_bytes_; }

 private:
  static constexpr std::size_t kTableBytes = 147;
  static constexpr std::size_t kBoxBytes = 512;
  struct Servo {
    JointServo spec;
    std::array<std::uint8_t, kTableBytes> table{};
    bool silent = false;
    bool late = false;
  };

  void handle(const Packet& p);
  void reply(Servo& s, std::uint8_t error, std::span<const std::uint8_t> data);
  // Writes data at address; the status error byte (0 when taken).
  std::uint8_t write_table(Servo& s, std::uint16_t address, std::span<const std::uint8_t> data);
  Servo* find(std::uint8_t id);

  std::array<Servo, kJointCount> servos_{};
  std::array<std::uint8_t, 256> rx_buffer_{};
  PacketDecoder decoder_;
  std::array<std::uint8_t, kBoxBytes> outbox_{};
  std::size_t outbox_size_ = 0;
  std::array<std::uint8_t, kBoxBytes> held_{};
  std::size_t held_size_ = 0;
  std::uint32_t sync_reads_ = 0;
  std::uint32_t sync_writes_ = 0;
  std::uint32_t bad_packets_ = 0;
  std::uint32_t dropped_bytes_ = 0;
};

}  // namespace turner::hal::dynamixel

// One arm's servos on one Dynamixel bus, in current mode: the setup that puts them there,
// then one cycle per 2 ms period —
//
//   request()      Sync Read of present current, velocity and position (126…135), all IDs
//   poll()         takes the status packets as they arrive (call it until complete())
//   read_angles()  the period's angles, or false naming the servo that did not answer
//   write_torques() Sync Write of goal current (102), no reply
//
// Nothing blocks: bytes the port cannot take now wait in a small queue that poll() drains
// (a UART with a one-byte buffer takes one at a time).
//
// Faults: a servo whose reply is missing when the angles are read is `silent` for that
// period (`bad_reply` when garbled packets were seen instead); one whose reply comes after
// that is `late`; a status whose alert bit is set is a `hardware_error`, and the next
// request reads that servo's Hardware Error Status into the fault's code; an error in the
// status's error byte is an `instruction_error`. Silent and late clear when a period is
// whole again; hardware and instruction errors stay until clear_fault().
//
// Software joint limits: current mode switches the servos' own position limits off, so the
// controller's limits (ControllerConfig::limits, SAFE on a joint beyond its range) are the
// only ones; the goal current is always within the Current Limit set at setup.
//
// Memory: about 300 bytes an arm; no call allocates.
#pragma once

#include <cstdint>
#include <cstring>

#include "turner/hal/byte_link.hpp"
#include "turner/hal/dynamixel/packet.hpp"
#include "turner/hal/dynamixel/servo_config.hpp"
#include "turner/wire/joint_fault.hpp"

namespace turner::hal::dynamixel {

enum class SetupState : std::uint8_t { in_progress, done, failed };

struct BusTiming {
  std::uint32_t last_cycle_us = 0;  // Sync Read sent → last status in, the latest whole period
  std::uint32_t worst_cycle_us = 0;
  std::uint32_t cycles = 0;          // whole periods
  std::uint64_t total_cycle_us = 0;  // over the whole periods, for the mean
  std::uint32_t bad_packets = 0;     // CRC, length or stuffing errors since start
  std::uint32_t bytes_out = 0;       // per period: Sync Read + Sync Write
  std::uint32_t bytes_in = 0;        // per period: the status packets
};

template <ByteLink Port>
class ArmServos {
 public:
  ArmServos(Port& port, const ArmServoConfig& config, std::uint8_t arm)
      : port_(port), config_(config), decoder_(rx_packet_) {
    fault_.arm = arm;
  }

  // Runs the setup one step further; call until done or failed (the fault says why).
  SetupState setup(std::uint32_t now_us) {
    if (setup_ == SetupState::failed || setup_ == SetupState::done) return setup_;
    poll(now_us);
    if (setup_ == SetupState::failed) return setup_;
    if (awaiting_) {
      if (now_us - sent_us_ < config_.reply_timeout_us) return setup_;
      awaiting_ = false;
      if (++tries_ >= config_.attempts) return fail_setup(wire::JointFaultKind::silent, 0);
    }
    if (step_ == kSetupSteps * kJointCount) {
      setup_ = SetupState::done;
      return setup_;
    }
    send_setup_step();
    sent_us_ = now_us;
    awaiting_ = true;
    return setup_;
  }

  // Starts a period: what came in since the last poll is taken first (replies to the last
  // request that missed their period), then the Sync Read goes out.
  void request(std::uint32_t now_us) {
    poll(now_us);
    if (read_hardware_error_) {
      const std::uint8_t p[4] = {address::hardware_error_status & 0xFF, 0, 1, 0};
      queue(fault_.servo_id, Instruction::read, p);
      read_hardware_error_ = false;
      reading_hardware_error_ = true;
    }
    std::uint8_t p[4 + kJointCount] = {address::present_block & 0xFF, address::present_block >> 8,
                                       address::present_block_bytes, 0};
    for (std::size_t i = 0; i < kJointCount; ++i) p[4 + i] = config_.joints[i].id;
    period_bytes_out_ = 0;
    period_bytes_in_ = 0;
    queue(kBroadcastId, Instruction::sync_read, p);
    answered_ = 0;
    bad_this_period_ = 0;
    deadline_passed_ = false;
    requested_us_ = now_us;
  }

  void poll(std::uint32_t now_us) {
    flush();
    std::uint8_t chunk[64];
    for (;;) {
      const std::size_t n = port_.read(chunk);
      if (n == 0) break;
      period_bytes_in_ += static_cast<std::uint32_t>(n);
      std::span<const std::uint8_t> rest(chunk, n);
      while (!rest.empty()) {
        PacketDecoder::Result r;
        rest = rest.subspan(decoder_.push(rest, r));
        if (r.error != DecodeError::none) {
          ++timing_.bad_packets;
          ++bad_this_period_;
        }
        if (r.complete) take(r.packet, now_us);
      }
    }
  }

  [[nodiscard]] bool complete() const { return answered_ == kAllJoints; }

  // The period's angles; false when a servo's reply is missing (the fault names it).
  bool read_angles(PerJoint<float>& angle) {
    deadline_passed_ = true;
    if (!complete()) {
      if (periods_missing_ < UINT32_MAX) ++periods_missing_;
      for (std::size_t i = 0; i < kJointCount; ++i) {
        if ((answered_ & (1u << i)) != 0) continue;
        // A servo whose last reply came late is still late, not silent.
        if (fault_.kind == wire::JointFaultKind::late && fault_.joint == i + 1) break;
        const wire::JointFaultKind kind =
            bad_this_period_ > 0 ? wire::JointFaultKind::bad_reply : wire::JointFaultKind::silent;
        report(kind, i, bad_this_period_ > 255 ? 255 : static_cast<std::uint8_t>(bad_this_period_));
        break;
      }
      return false;
    }
    periods_missing_ = 0;
    if (fault_.kind == wire::JointFaultKind::silent || fault_.kind == wire::JointFaultKind::late ||
        fault_.kind == wire::JointFaultKind::bad_reply) {
      fault_.kind = wire::JointFaultKind::none;
    }
    for (std::size_t i = 0; i < kJointCount; ++i) angle[i] = angle_from_counts(config_.joints[i], position_[i]);
    return true;
  }

  // Goal currents for the torques, within the current limits; false when the port's queue
  // could not take the packet.
  bool write_torques(const PerJoint<float>& torque) {
    std::uint8_t p[4 + 3 * kJointCount] = {address::goal_current & 0xFF, 0, 2, 0};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const auto units = static_cast<std::uint16_t>(current_units_from_torque(config_.joints[i], torque[i]));
      p[4 + 3 * i] = config_.joints[i].id;
      p[5 + 3 * i] = static_cast<std::uint8_t>(units);
      p[6 + 3 * i] = static_cast<std::uint8_t>(units >> 8);
    }
    const bool queued = queue(kBroadcastId, Instruction::sync_write, p);
    timing_.bytes_out = period_bytes_out_;
    return queued;
  }

  [[nodiscard]] const wire::JointFault& fault() const { return fault_; }
  // Whether the fault stays until clear_fault() (a hardware or instruction error, a servo the
  // setup refused), rather than passing once a period is whole.
  [[nodiscard]] bool fault_latched() const { return latches(fault_.kind); }
  // Periods in a row whose angles were not whole, 0 once one is: how long a silence has lasted.
  [[nodiscard]] std::uint32_t periods_missing() const { return periods_missing_; }
  void clear_fault() {
    const std::uint8_t arm = fault_.arm;
    fault_ = wire::JointFault{};
    fault_.arm = arm;
  }
  [[nodiscard]] const BusTiming& timing() const { return timing_; }
  [[nodiscard]] SetupState setup_state() const { return setup_; }
  // What the servos measured in the last whole period, for diagnostics.
  [[nodiscard]] float velocity(std::size_t i) const { return velocity_from_units(config_.joints[i], velocity_[i]); }
  [[nodiscard]] float torque(std::size_t i) const { return torque_from_current_units(config_.joints[i], current_[i]); }

 private:
  static constexpr std::uint32_t kAllJoints = (1u << kJointCount) - 1;
  // Ping; torque off (EEPROM writes need it); return delay; current mode; current limit;
  // watchdog cleared (a previous watchdog trip locks the goals); goal current 0; torque on;
  // watchdog armed (from here on the servos stop by themselves if the firmware does).
  static constexpr std::size_t kSetupSteps = 9;
  static constexpr std::size_t kQueueBytes =
      packet_capacity(4 + 3 * kJointCount) + packet_capacity(4 + kJointCount) + packet_capacity(4);

  SetupState fail_setup(wire::JointFaultKind kind, std::uint8_t code) {
    report(kind, step_ % kJointCount, code);
    setup_ = SetupState::failed;
    return setup_;
  }

  void send_setup_step() {
    const std::size_t phase = step_ / kJointCount;
    const JointServo& s = config_.joints[step_ % kJointCount];
    struct Write {
      std::uint16_t address;
      std::uint16_t value;
      std::uint8_t size;
    };
    const Write writes[kSetupSteps - 1] = {
        {address::torque_enable, 0, 1},
        {address::return_delay_time, config_.return_delay_2us, 1},
        {address::operating_mode, kCurrentControlMode, 1},
        {address::current_limit, s.current_limit, 2},
        {address::bus_watchdog, 0, 1},
        {address::goal_current, 0, 2},
        {address::torque_enable, 1, 1},
        {address::bus_watchdog, config_.watchdog_20ms, 1},
    };
    if (phase == 0) {
      queue(s.id, Instruction::ping, {});
      return;
    }
    const Write& w = writes[phase - 1];
    const std::uint8_t p[4] = {static_cast<std::uint8_t>(w.address), static_cast<std::uint8_t>(w.address >> 8),
                               static_cast<std::uint8_t>(w.value), static_cast<std::uint8_t>(w.value >> 8)};
    queue(s.id, Instruction::write, std::span<const std::uint8_t>(p, 2u + w.size));
  }

  // A status packet during setup answers the step in flight.
  void take_setup_reply(const Packet& p) {
    const JointServo& s = config_.joints[step_ % kJointCount];
    if (!awaiting_ || p.id != s.id) return;
    awaiting_ = false;
    const std::uint8_t error = p.error();
    if ((error & kAlertBit) != 0) {
      fail_setup(wire::JointFaultKind::hardware_error, 0);
      read_hardware_error_ = true;
      return;
    }
    if (error != 0) {
      fail_setup(wire::JointFaultKind::setup_refused, error);
      return;
    }
    if (step_ / kJointCount == 0) {
      const std::span<const std::uint8_t> d = p.data();
      const auto model = static_cast<std::uint16_t>(d.size() >= 2 ? d[0] | (d[1] << 8) : 0);
      if (model != static_cast<std::uint16_t>(s.model)) {
        fail_setup(wire::JointFaultKind::wrong_model, static_cast<std::uint8_t>(model / 10 > 255 ? 255 : model / 10));
        return;
      }
    }
    ++step_;
    tries_ = 0;
  }

  void take(const Packet& p, std::uint32_t now_us) {
    if (p.instruction != Instruction::status) return;  // an echo of our own instruction
    if (setup_ != SetupState::done) {
      take_setup_reply(p);
      return;
    }
    std::size_t i = 0;
    while (i < kJointCount && config_.joints[i].id != p.id) ++i;
    if (i == kJointCount) return;  // not one of this arm's servos
    const std::uint8_t error = p.error();
    const std::span<const std::uint8_t> d = p.data();
    if (reading_hardware_error_ && p.id == fault_.servo_id && d.size() == 1) {
      reading_hardware_error_ = false;
      if (fault_.kind == wire::JointFaultKind::hardware_error) fault_.code = d[0];
      return;
    }
    if ((error & kAlertBit) != 0 && fault_.kind != wire::JointFaultKind::hardware_error) {
      report(wire::JointFaultKind::hardware_error, i, 0);
      read_hardware_error_ = true;
    } else if ((error & 0x7Fu) != 0 && fault_.kind != wire::JointFaultKind::hardware_error) {
      report(wire::JointFaultKind::instruction_error, i, error);
    }
    if (d.size() != address::present_block_bytes) return;
    current_[i] = static_cast<std::int16_t>(d[0] | (d[1] << 8));
    velocity_[i] =
        static_cast<std::int32_t>(static_cast<std::uint32_t>(d[2]) | (static_cast<std::uint32_t>(d[3]) << 8) |
                                  (static_cast<std::uint32_t>(d[4]) << 16) | (static_cast<std::uint32_t>(d[5]) << 24));
    position_[i] =
        static_cast<std::int32_t>(static_cast<std::uint32_t>(d[6]) | (static_cast<std::uint32_t>(d[7]) << 8) |
                                  (static_cast<std::uint32_t>(d[8]) << 16) | (static_cast<std::uint32_t>(d[9]) << 24));
    if (deadline_passed_) {
      report(wire::JointFaultKind::late, i, 0);
      return;
    }
    answered_ |= 1u << i;
    if (complete()) {
      timing_.last_cycle_us = now_us - requested_us_;
      if (timing_.last_cycle_us > timing_.worst_cycle_us) timing_.worst_cycle_us = timing_.last_cycle_us;
      ++timing_.cycles;
      timing_.total_cycle_us += timing_.last_cycle_us;
      timing_.bytes_in = period_bytes_in_;
    }
  }

  static bool latches(wire::JointFaultKind kind) {
    return kind == wire::JointFaultKind::hardware_error || kind == wire::JointFaultKind::instruction_error ||
           kind == wire::JointFaultKind::wrong_model || kind == wire::JointFaultKind::setup_refused;
  }

  // Keeps the first of the serious faults; silent and late only replace each other.
  void report(wire::JointFaultKind kind, std::size_t joint_index, std::uint8_t code) {
    if (latches(fault_.kind)) return;
    fault_.kind = kind;
    fault_.joint = static_cast<std::uint8_t>(joint_index + 1);
    fault_.servo_id = config_.joints[joint_index].id;
    fault_.code = code;
  }

  bool queue(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params) {
    const std::size_t n = encode(id, instruction, params, std::span<std::uint8_t>(tx_).subspan(tx_size_));
    if (n == 0) return false;
    tx_size_ += n;
    period_bytes_out_ += static_cast<std::uint32_t>(n);
    flush();
    return true;
  }

  void flush() {
    while (tx_sent_ < tx_size_) {
      const std::size_t n = port_.write(std::span<const std::uint8_t>(tx_).subspan(tx_sent_, tx_size_ - tx_sent_));
      if (n == 0) break;
      tx_sent_ += n;
    }
    if (tx_sent_ == tx_size_) tx_sent_ = tx_size_ = 0;
  }

  Port& port_;
  ArmServoConfig config_;
  std::uint8_t rx_packet_[64]{};
  PacketDecoder decoder_;
  std::uint8_t tx_[kQueueBytes]{};
  std::size_t tx_size_ = 0;
  std::size_t tx_sent_ = 0;

  SetupState setup_ = SetupState::in_progress;
  std::size_t step_ = 0;
  std::uint8_t tries_ = 0;
  bool awaiting_ = false;
  std::uint32_t sent_us_ = 0;

  std::uint32_t answered_ = 0;
  std::uint32_t periods_missing_ = 0;
  bool deadline_passed_ = false;
  std::uint32_t bad_this_period_ = 0;
  std::uint32_t requested_us_ = 0;
  std::uint32_t period_bytes_out_ = 0;
  std::uint32_t period_bytes_in_ = 0;
  bool read_hardware_error_ = false;
  bool reading_hardware_error_ = false;
  PerJoint<std::int16_t> current_{};
  PerJoint<std::int32_t> velocity_{};
  PerJoint<std::int32_t> position_{};
  wire::JointFault fault_{};
  BusTiming timing_{};
};

}  // namespace turner::hal::dynamixel

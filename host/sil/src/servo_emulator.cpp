#include "turner/sil/servo_emulator.hpp"

#include <cmath>

#include "turner/hal/dynamixel/control_table.hpp"

namespace turner::sil {
namespace dx = hal::dynamixel;
namespace {

constexpr std::uint8_t kFirmwareVersion = 45;
constexpr std::uint8_t kAccessError = static_cast<std::uint8_t>(dx::InstructionError::access);
constexpr std::uint8_t kDataLengthError = static_cast<std::uint8_t>(dx::InstructionError::data_length);
constexpr std::uint8_t kInstructionError = static_cast<std::uint8_t>(dx::InstructionError::instruction);
constexpr std::uint8_t kDataLimitError = static_cast<std::uint8_t>(dx::InstructionError::data_limit);

void put16(std::uint8_t* at, std::uint16_t v) {
  at[0] = static_cast<std::uint8_t>(v);
  at[1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(std::uint8_t* at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) at[k] = static_cast<std::uint8_t>(v >> (8 * k));
}
std::uint16_t get16(const std::uint8_t* at) { return static_cast<std::uint16_t>(at[0] | (at[1] << 8)); }

}  // namespace

ServoEmulator::ServoEmulator(const dx::ArmServoConfig& arm) : rx_buffer_(256), decoder_(rx_buffer_) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    Servo& s = servos_[i];
    s.spec = arm.joints[i];
    put16(&s.table[dx::address::model_number], static_cast<std::uint16_t>(s.spec.model));
    s.table[6] = kFirmwareVersion;
    s.table[7] = s.spec.id;
    s.table[dx::address::return_delay_time] = 250;  // the factory settings
    s.table[dx::address::operating_mode] = 3;
    put16(&s.table[dx::address::current_limit], dx::max_current_limit(s.spec.model));
  }
}

ServoEmulator::Servo* ServoEmulator::find(std::uint8_t id) {
  for (Servo& s : servos_) {
    if (s.spec.id == id) return &s;
  }
  return nullptr;
}

void ServoEmulator::set_present(const PerJoint<double>& theta, const PerJoint<double>& omega,
                                const PerJoint<double>& torque) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    Servo& s = servos_[i];
    const double direction = static_cast<double>(s.spec.direction);
    const auto counts = static_cast<std::int32_t>(dx::kCenterCount + std::lround(direction * theta[i] / static_cast<double>(dx::kRadPerCount)));
    const auto velocity = static_cast<std::int32_t>(std::lround(direction * omega[i] / static_cast<double>(dx::kVelocityUnit_rad_s)));
    const double amps = direction * torque[i] / static_cast<double>(s.spec.torque_constant_Nm_per_A);
    const auto current = static_cast<std::int16_t>(std::lround(amps / static_cast<double>(dx::kCurrentUnit_A)));
    put16(&s.table[dx::address::present_current], static_cast<std::uint16_t>(current));
    put32(&s.table[dx::address::present_velocity], static_cast<std::uint32_t>(velocity));
    put32(&s.table[dx::address::present_position], static_cast<std::uint32_t>(counts));
  }
}

void ServoEmulator::receive(std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) {
    const dx::PacketDecoder::Result r = decoder_.push(b);
    if (r.error != dx::DecodeError::none) ++bad_packets_;
    if (r.complete) handle(r.packet);
  }
}

void ServoEmulator::reply(Servo& s, std::uint8_t error, std::span<const std::uint8_t> data) {
  if (s.silent) return;
  if (s.table[dx::address::hardware_error_status] != 0) error |= dx::kAlertBit;
  std::vector<std::uint8_t> params;
  params.push_back(error);
  params.insert(params.end(), data.begin(), data.end());
  std::vector<std::uint8_t> packet(dx::packet_capacity(params.size()));
  packet.resize(dx::encode(s.spec.id, dx::Instruction::status, params, packet));
  std::vector<std::uint8_t>& to = s.late ? held_ : outbox_;
  to.insert(to.end(), packet.begin(), packet.end());
}

void ServoEmulator::release_late() {
  outbox_.insert(outbox_.end(), held_.begin(), held_.end());
  held_.clear();
}

std::uint8_t ServoEmulator::write_table(Servo& s, std::uint16_t address, std::span<const std::uint8_t> data) {
  if (address + data.size() > kTableBytes || data.empty()) return kAccessError;
  const bool eeprom = address < dx::address::torque_enable;
  if (eeprom && s.table[dx::address::torque_enable] != 0) return kAccessError;
  if (address == dx::address::goal_current && data.size() >= 2) {
    const auto goal = static_cast<std::int16_t>(get16(data.data()));
    const auto limit = static_cast<std::int32_t>(get16(&s.table[dx::address::current_limit]));
    if (goal > limit || goal < -limit) return kDataLimitError;
  }
  if (address == dx::address::current_limit && data.size() >= 2 &&
      get16(data.data()) > dx::max_current_limit(s.spec.model)) {
    return kDataLimitError;
  }
  for (std::size_t k = 0; k < data.size(); ++k) s.table[address + k] = data[k];
  return 0;
}

void ServoEmulator::handle(const dx::Packet& p) {
  const std::span<const std::uint8_t> q = p.params;
  switch (p.instruction) {
    case dx::Instruction::ping: {
      Servo* s = find(p.id);
      if (s == nullptr) return;
      const std::uint8_t data[3] = {s->table[0], s->table[1], s->table[6]};
      reply(*s, 0, data);
      return;
    }
    case dx::Instruction::read: {
      Servo* s = find(p.id);
      if (s == nullptr) return;
      if (q.size() != 4) return reply(*s, kDataLengthError, {});
      const std::uint16_t address = get16(q.data()), length = get16(q.data() + 2);
      if (address + length > kTableBytes) return reply(*s, kAccessError, {});
      reply(*s, 0, std::span<const std::uint8_t>(s->table.data() + address, length));
      return;
    }
    case dx::Instruction::write: {
      Servo* s = find(p.id);
      if (s == nullptr) return;
      if (q.size() < 3) return reply(*s, kDataLengthError, {});
      reply(*s, write_table(*s, get16(q.data()), q.subspan(2)), {});
      return;
    }
    case dx::Instruction::sync_read: {
      if (p.id != dx::kBroadcastId || q.size() < 4) return;
      ++sync_reads_;
      const std::uint16_t address = get16(q.data()), length = get16(q.data() + 2);
      for (const std::uint8_t id : q.subspan(4)) {
        Servo* s = find(id);
        if (s == nullptr) continue;
        if (address + length > kTableBytes) {
          reply(*s, kAccessError, {});
          continue;
        }
        reply(*s, 0, std::span<const std::uint8_t>(s->table.data() + address, length));
      }
      return;
    }
    case dx::Instruction::sync_write: {
      if (p.id != dx::kBroadcastId || q.size() < 4) return;
      ++sync_writes_;
      const std::uint16_t address = get16(q.data()), length = get16(q.data() + 2);
      for (std::size_t at = 4; at + 1 + length <= q.size(); at += 1u + length) {
        if (Servo* s = find(q[at])) write_table(*s, address, q.subspan(at + 1, length));
      }
      return;
    }
    default:
      if (Servo* s = find(p.id)) reply(*s, kInstructionError, {});
      return;
  }
}

PerJoint<float> ServoEmulator::goal_torque() const {
  PerJoint<float> tau{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const Servo& s = servos_[i];
    const bool driving = s.table[dx::address::torque_enable] != 0 && s.table[dx::address::hardware_error_status] == 0 &&
                         s.table[dx::address::operating_mode] == dx::kCurrentControlMode;
    if (!driving) continue;
    const auto units = static_cast<std::int16_t>(get16(&s.table[dx::address::goal_current]));
    tau[i] = dx::torque_from_current_units(s.spec, units);
  }
  return tau;
}

bool ServoEmulator::torque_enabled(std::size_t i) const { return servos_[i].table[dx::address::torque_enable] != 0; }
std::uint8_t ServoEmulator::operating_mode(std::size_t i) const { return servos_[i].table[dx::address::operating_mode]; }
std::uint16_t ServoEmulator::current_limit(std::size_t i) const { return get16(&servos_[i].table[dx::address::current_limit]); }
std::uint8_t ServoEmulator::return_delay(std::size_t i) const { return servos_[i].table[dx::address::return_delay_time]; }
std::uint8_t ServoEmulator::watchdog(std::size_t i) const { return servos_[i].table[dx::address::bus_watchdog]; }

void ServoEmulator::set_silent(std::size_t i, bool silent) { servos_[i].silent = silent; }
void ServoEmulator::set_late(std::size_t i, bool late) { servos_[i].late = late; }
void ServoEmulator::raise_hardware_error(std::size_t i, std::uint8_t bits) {
  servos_[i].table[dx::address::hardware_error_status] = bits;
}
void ServoEmulator::set_model_number(std::size_t i, std::uint16_t model) {
  put16(&servos_[i].table[dx::address::model_number], model);
}

}  // namespace turner::sil

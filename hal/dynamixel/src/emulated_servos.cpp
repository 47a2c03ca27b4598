#include "turner/hal/dynamixel/emulated_servos.hpp"

#include "turner/hal/dynamixel/control_table.hpp"

namespace turner::hal::dynamixel {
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

std::int32_t round_to_int(float v) { return static_cast<std::int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f); }

// Appends bytes to a fixed box; false (nothing appended) when they do not fit.
template <std::size_t N>
bool append(std::array<std::uint8_t, N>& box, std::size_t& size, std::span<const std::uint8_t> bytes) {
  if (bytes.size() > N - size) return false;
  for (const std::uint8_t b : bytes) box[size++] = b;
  return true;
}

}  // namespace

EmulatedServos::EmulatedServos(const ArmServoConfig& arm) : decoder_(rx_buffer_) {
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

EmulatedServos::Servo* EmulatedServos::find(std::uint8_t id) {
  for (Servo& s : servos_) {
    if (s.spec.id == id) return &s;
  }
  return nullptr;
}

void EmulatedServos::set_present(const PerJoint<float>& theta, const PerJoint<float>& omega,
                                 const PerJoint<float>& torque) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    Servo& s = servos_[i];
    const std::int32_t counts = counts_from_angle(s.spec, theta[i]);
    const std::int32_t velocity = round_to_int(s.spec.direction * omega[i] / dx::kVelocityUnit_rad_s);
    const auto current = static_cast<std::int16_t>(
        round_to_int(s.spec.direction * torque[i] / (s.spec.torque_constant_Nm_per_A * dx::kCurrentUnit_A)));
    put16(&s.table[dx::address::present_current], static_cast<std::uint16_t>(current));
    put32(&s.table[dx::address::present_velocity], static_cast<std::uint32_t>(velocity));
    put32(&s.table[dx::address::present_position], static_cast<std::uint32_t>(counts));
  }
}

void EmulatedServos::receive(std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    dx::PacketDecoder::Result r;
    bytes = bytes.subspan(decoder_.push(bytes, r));
    if (r.error != dx::DecodeError::none) ++bad_packets_;
    if (r.complete) handle(r.packet);
  }
}

void EmulatedServos::reply(Servo& s, std::uint8_t error, std::span<const std::uint8_t> data) {
  if (s.silent) return;
  if (s.table[dx::address::hardware_error_status] != 0) error |= dx::kAlertBit;
  std::array<std::uint8_t, 1 + kTableBytes> params{};
  params[0] = error;
  const std::size_t n = data.size() < kTableBytes ? data.size() : kTableBytes;
  for (std::size_t k = 0; k < n; ++k) params[1 + k] = data[k];
  std::array<std::uint8_t, dx::packet_capacity(1 + kTableBytes)> packet{};
  const std::size_t size = dx::encode(s.spec.id, dx::Instruction::status, std::span(params).first(1 + n), packet);
  const std::span<const std::uint8_t> bytes(packet.data(), size);
  const bool kept = s.late ? append(held_, held_size_, bytes) : append(outbox_, outbox_size_, bytes);
  if (!kept) dropped_bytes_ += static_cast<std::uint32_t>(size);
}

void EmulatedServos::release_late() {
  if (!append(outbox_, outbox_size_, std::span<const std::uint8_t>(held_.data(), held_size_))) {
    dropped_bytes_ += static_cast<std::uint32_t>(held_size_);
  }
  held_size_ = 0;
}

std::uint8_t EmulatedServos::write_table(Servo& s, std::uint16_t address, std::span<const std::uint8_t> data) {
  if (static_cast<std::size_t>(address) + data.size() > kTableBytes || data.empty()) return kAccessError;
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

void EmulatedServos::handle(const dx::Packet& p) {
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
      if (static_cast<std::size_t>(address) + length > kTableBytes) return reply(*s, kAccessError, {});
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
        if (static_cast<std::size_t>(address) + length > kTableBytes) {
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

PerJoint<float> EmulatedServos::goal_torque() const {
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

bool EmulatedServos::torque_enabled(std::size_t i) const { return servos_[i].table[dx::address::torque_enable] != 0; }
std::uint8_t EmulatedServos::operating_mode(std::size_t i) const {
  return servos_[i].table[dx::address::operating_mode];
}
std::uint16_t EmulatedServos::current_limit(std::size_t i) const {
  return get16(&servos_[i].table[dx::address::current_limit]);
}
std::uint8_t EmulatedServos::return_delay(std::size_t i) const {
  return servos_[i].table[dx::address::return_delay_time];
}
std::uint8_t EmulatedServos::watchdog(std::size_t i) const { return servos_[i].table[dx::address::bus_watchdog]; }

void EmulatedServos::set_silent(std::size_t i, bool silent) { servos_[i].silent = silent; }
void EmulatedServos::set_late(std::size_t i, bool late) { servos_[i].late = late; }
void EmulatedServos::raise_hardware_error(std::size_t i, std::uint8_t bits) {
  servos_[i].table[dx::address::hardware_error_status] = bits;
}
void EmulatedServos::set_model_number(std::size_t i, std::uint16_t model) {
  put16(&servos_[i].table[dx::address::model_number], model);
}

}  // namespace turner::hal::dynamixel

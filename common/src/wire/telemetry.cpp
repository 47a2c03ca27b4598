#include "turner/wire/telemetry.hpp"

#include "turner/math/scalar.hpp"
#include "turner/wire/byte_io.hpp"
#include "turner/wire/messages.hpp"

namespace turner::wire {
namespace {

constexpr std::uint8_t kHasLeader = 1;

void put_arm(ByteWriter& w, const control::ArmResponse& arm) {
  for (const float v : arm.theta) w.i16(quantise(v, kThetaPerUnit_rad));
  for (const float v : arm.omega) w.i16(quantise(v, kOmegaPerUnit_rad_s));
  for (const float v : arm.tau) w.i16(quantise(v, kTauPerUnit_Nm));
}

control::ArmResponse get_arm(ByteReader& r) {
  control::ArmResponse arm;
  for (float& v : arm.theta) v = dequantise(r.i16(), kThetaPerUnit_rad);
  for (float& v : arm.omega) v = dequantise(r.i16(), kOmegaPerUnit_rad_s);
  for (float& v : arm.tau) v = dequantise(r.i16(), kTauPerUnit_Nm);
  return arm;
}

}  // namespace

std::int16_t quantise(float value, float per_unit) {
  if (!math::is_finite(value)) return kNotFinite;
  const float units = value / per_unit;
  if (units >= 32767.0f) return 32767;
  if (units <= -32767.0f) return -32767;
  return static_cast<std::int16_t>(units < 0.0f ? units - 0.5f : units + 0.5f);
}

float dequantise(std::int16_t code, float per_unit) {
  if (code == kNotFinite) return __builtin_nanf("");
  return static_cast<float>(code) * per_unit;
}

std::size_t encode_telemetry(const TelemetrySample& s, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(MessageType::telemetry)).u16(s.sequence).u8(static_cast<std::uint8_t>(s.mode));
  w.u8(s.has_leader ? kHasLeader : 0);
  put_arm(w, s.follower);
  if (s.has_leader) put_arm(w, s.leader);
  return w.ok() ? w.size() : 0;
}

std::optional<TelemetrySample> decode_telemetry(std::span<const std::uint8_t> message) {
  ByteReader r(message);
  if (r.u8() != static_cast<std::uint8_t>(MessageType::telemetry)) return std::nullopt;
  TelemetrySample s;
  s.sequence = r.u16();
  const std::uint8_t mode = r.u8();
  s.has_leader = (r.u8() & kHasLeader) != 0;
  s.follower = get_arm(r);
  if (s.has_leader) s.leader = get_arm(r);
  if (!r.exhausted() || mode > static_cast<std::uint8_t>(Mode::safe)) return std::nullopt;
  s.mode = static_cast<Mode>(mode);
  return s;
}

CanFrame can_telemetry_frame(const TelemetrySample& s, std::uint32_t k) {
  const bool leader = k >= kCanFramesPerArm;
  const std::size_t j = k % kCanFramesPerArm;
  const control::ArmResponse& arm = leader ? s.leader : s.follower;
  CanFrame f;
  f.id = kCanTelemetryBaseId + k;
  f.dlc = 8;
  ByteWriter w(f.data);
  w.u8(static_cast<std::uint8_t>(s.sequence)).u8(static_cast<std::uint8_t>(s.mode));
  w.i16(quantise(arm.theta[j], kThetaPerUnit_rad)).i16(quantise(arm.omega[j], kOmegaPerUnit_rad_s));
  w.i16(quantise(arm.tau[j], kTauPerUnit_Nm));
  return f;
}

std::optional<TelemetrySample> CanTelemetryAssembler::on_frame(const CanFrame& f) {
  if (f.id < kCanTelemetryBaseId || f.id >= kCanTelemetryBaseId + kCanTelemetryIds || f.dlc != 8) return std::nullopt;
  const std::uint32_t k = f.id - kCanTelemetryBaseId;
  ByteReader r(f.data);
  const std::uint8_t sequence = r.u8();
  const std::uint8_t mode = r.u8();
  if (mode > static_cast<std::uint8_t>(Mode::safe)) return std::nullopt;
  if (!open_ || sequence != sequence_) {
    if (open_) ++incomplete_;
    const std::uint8_t step = started_ ? static_cast<std::uint8_t>(sequence - sequence_) : 0;
    widened_ = static_cast<std::uint16_t>(widened_ + step);
    started_ = true;
    open_ = true;
    sequence_ = sequence;
    have_ = 0;
    building_ = TelemetrySample{};
    building_.sequence = widened_;
    building_.mode = static_cast<Mode>(mode);
    building_.has_leader = building_.mode == Mode::teleop || building_.mode == Mode::autonomous;
  }
  const std::size_t j = k % kCanFramesPerArm;
  control::ArmResponse& arm = k >= kCanFramesPerArm ? building_.leader : building_.follower;
  arm.theta[j] = dequantise(r.i16(), kThetaPerUnit_rad);
  arm.omega[j] = dequantise(r.i16(), kOmegaPerUnit_rad_s);
  arm.tau[j] = dequantise(r.i16(), kTauPerUnit_Nm);
  have_ |= 1u << k;
  const std::uint32_t all = (1u << can_telemetry_frames(building_.has_leader)) - 1u;
  if ((have_ & all) != all) return std::nullopt;
  open_ = false;
  return building_;
}

}  // namespace turner::wire

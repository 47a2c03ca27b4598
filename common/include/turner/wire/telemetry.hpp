// Telemetry: the follower's response every n-th control tick, with the leader's in teleop
// (the operator's arm) and autonomous (the model's command), numbered so that the host can
// tell a lost sample from a late one.
//
// Each value is an int16 in fixed units: θ in 1e-4 rad (±3.27 rad covers every joint's
// range), θ̇ in 1e-3 rad/s (±32.7 rad/s, five times the fastest joint's no-load speed), τ
// in 1e-3 N·m (±32.7 N·m, three times the strongest stall torque). The encoders resolve
// 1.5e-3 rad, so nothing measured is lost. A non-finite value travels as −32768.
//
// Serial: one telemetry message, [0xC0][sequence u16][mode u8][flags u8][follower θ[8] θ̇[8]
// τ[8]][leader, if flag bit 0], 53 or 101 bytes.
// CAN: one single frame per arm and joint, identifier kCanTelemetryBaseId + 8·arm + joint
// (arm 0 follower, 1 leader), data [sequence u8][mode u8][θ i16][θ̇ i16][τ i16]: 8 frames
// a sample for the follower, 16 with the leader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "turner/control/arm_response.hpp"
#include "turner/wire/can_frame.hpp"
#include "turner/wire/mode.hpp"
#include "turner/wire/protocol.hpp"

namespace turner::wire {

inline constexpr float kThetaPerUnit_rad = 1e-4f;
inline constexpr float kOmegaPerUnit_rad_s = 1e-3f;
inline constexpr float kTauPerUnit_Nm = 1e-3f;
inline constexpr std::int16_t kNotFinite = -32768;

struct TelemetrySample {
  std::uint16_t sequence = 0;
  Mode mode = Mode::idle;
  bool has_leader = false;
  control::ArmResponse follower;
  control::ArmResponse leader;
};

std::int16_t quantise(float value, float per_unit);
float dequantise(std::int16_t code, float per_unit);

inline constexpr std::size_t kTelemetryMessageBytes = 5 + 48;
inline constexpr std::size_t kTelemetryWithLeaderBytes = kTelemetryMessageBytes + 48;

std::size_t encode_telemetry(const TelemetrySample& sample, std::span<std::uint8_t> out);
std::optional<TelemetrySample> decode_telemetry(std::span<const std::uint8_t> message);

inline constexpr std::uint32_t kCanFramesPerArm = 8;
inline constexpr std::uint32_t kCanTelemetryIds = 2 * kCanFramesPerArm;

constexpr std::uint32_t can_telemetry_frames(bool has_leader) { return (has_leader ? 2 : 1) * kCanFramesPerArm; }

// Frame k of can_telemetry_frames(sample.has_leader): follower joints, then leader joints.
CanFrame can_telemetry_frame(const TelemetrySample& sample, std::uint32_t k);

// Bus load of telemetry at rate_hz samples a second on a bus of bitrate bit/s, in parts per
// thousand: nominal frame length and with the worst-case bit stuffing.
constexpr std::uint32_t can_telemetry_load_permille(bool has_leader, std::uint32_t rate_hz, std::uint32_t bitrate,
                                                    bool worst_stuffing) {
  const std::uint32_t bits = worst_stuffing ? can_frame_bits_worst_stuffing(8) : can_frame_bits(8);
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(can_telemetry_frames(has_leader)) * rate_hz * bits *
                                    1000u / bitrate);
}

// Joins the single frames of CAN telemetry back into samples. A sample is complete when
// every frame of it arrived; one left incomplete when frames of a newer sample come is
// counted as lost. The 8-bit frame sequence is widened to 16 bits for the sample.
class CanTelemetryAssembler {
 public:
  // Nothing, or a sample completed by this frame; frames that are not telemetry are ignored.
  std::optional<TelemetrySample> on_frame(const CanFrame& frame);
  [[nodiscard]] std::uint32_t incomplete() const { return incomplete_; }

 private:
  TelemetrySample building_{};
  std::uint8_t sequence_ = 0;
  std::uint32_t have_ = 0;  // one bit per frame index
  bool open_ = false;
  std::uint16_t widened_ = 0;
  bool started_ = false;
  std::uint32_t incomplete_ = 0;
};

}  // namespace turner::wire

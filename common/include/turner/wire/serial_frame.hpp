// Packets on a byte stream (UART, pseudo-terminal): COBS([packet][CRC-32 LE]) then a zero
// delimiter. The CRC is the one of codec/crc32.hpp over the packet. A frame that fails COBS,
// is too short for its CRC, is too long for the receiver, or fails the CRC is dropped and
// counted; the sender's sequence number then lets the requester resend.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "turner/wire/cobs.hpp"
#include "turner/wire/protocol.hpp"

namespace turner::wire {

inline constexpr std::size_t kFrameCrcBytes = 4;
constexpr std::size_t serial_frame_max_bytes(std::size_t packet_bytes) {
  return cobs_max_encoded(packet_bytes + kFrameCrcBytes) + 1;
}
inline constexpr std::size_t kMaxSerialFrameBytes = serial_frame_max_bytes(kMaxPacketBytes);

// The frame's length including the delimiter, or nothing when out is too small.
std::optional<std::size_t> encode_serial_frame(std::span<const std::uint8_t> packet, std::span<std::uint8_t> out);

enum class FrameError : std::uint8_t { none, too_long, bad_stuffing, too_short, bad_crc };

struct FrameCounters {
  std::uint32_t frames = 0;
  std::uint32_t too_long = 0;
  std::uint32_t bad_stuffing = 0;
  std::uint32_t too_short = 0;
  std::uint32_t bad_crc = 0;
  [[nodiscard]] std::uint32_t errors() const { return too_long + bad_stuffing + too_short + bad_crc; }
};

// Collects bytes into its buffer until a delimiter, then checks the frame in place.
class SerialFrameDecoder {
 public:
  explicit SerialFrameDecoder(std::span<std::uint8_t> buffer) : buffer_(buffer) {}

  struct Result {
    FrameError error = FrameError::none;
    std::span<const std::uint8_t> packet;  // valid until the next push; empty when none
  };

  // One received byte; a packet or an error when it ended a frame.
  Result push(std::uint8_t byte);

  [[nodiscard]] const FrameCounters& counters() const { return counters_; }

 private:
  std::span<std::uint8_t> buffer_;
  std::size_t size_ = 0;
  bool overflowed_ = false;
  FrameCounters counters_{};
};

}  // namespace turner::wire

// The Transport over a byte link: serial frames (wire/serial_frame.hpp) in both directions.
// Transmit bytes wait in a fixed buffer until the link takes them; telemetry is dropped
// rather than let it crowd out a reply (kReplyReserve stays free for replies).
//
// Memory: kRxFrameBytes + kTxBytes + 64 bytes inside the object.
#pragma once

#include <cstring>

#include "turner/firmware/transport.hpp"
#include "turner/hal/byte_link.hpp"
#include "turner/wire/serial_frame.hpp"

namespace turner::firmware {

template <hal::ByteLink Link>
class SerialTransport {
 public:
  static constexpr std::size_t kRxFrameBytes = wire::kMaxSerialFrameBytes;
  static constexpr std::size_t kTxBytes = 4096;
  static constexpr std::size_t kReplyReserve = 256;

  explicit SerialTransport(Link& link) : link_(link), decoder_(std::span<std::uint8_t>(rx_frame_, kRxFrameBytes)) {}

  std::size_t receive(std::span<std::uint8_t> in, std::uint32_t) {
    for (;;) {
      if (staged_at_ == staged_size_) {
        staged_size_ = link_.read(staged_);
        staged_at_ = 0;
        if (staged_size_ == 0) return 0;
      }
      while (staged_at_ < staged_size_) {
        const wire::SerialFrameDecoder::Result r = decoder_.push(staged_[staged_at_++]);
        if (r.packet.empty()) continue;
        // The frame buffer holds a few bytes more than the largest packet (COBS's overhead is
        // not known before decoding): a packet that fits it but not in is too long all the same.
        if (r.packet.size() > in.size()) {
          ++too_long_;
          continue;
        }
        std::memcpy(in.data(), r.packet.data(), r.packet.size());
        return r.packet.size();
      }
    }
  }

  bool send(std::span<const std::uint8_t> packet, std::uint32_t now_ms) { return queue(packet, 0, now_ms); }

  bool send_telemetry(const wire::TelemetrySample& sample, std::uint32_t now_ms) {
    std::uint8_t packet[1 + wire::kTelemetryWithLeaderBytes];
    packet[0] = static_cast<std::uint8_t>(sample.sequence);
    const std::size_t n = wire::encode_telemetry(sample, std::span<std::uint8_t>(packet).subspan(1));
    return n != 0 && queue(std::span<const std::uint8_t>(packet, n + 1), kReplyReserve, now_ms);
  }

  void flush(std::uint32_t) {
    while (tx_at_ < tx_size_) {
      const std::size_t n = link_.write(std::span<const std::uint8_t>(tx_ + tx_at_, tx_size_ - tx_at_));
      if (n == 0) break;
      tx_at_ += n;
    }
    if (tx_at_ == tx_size_) tx_at_ = tx_size_ = 0;
  }

  [[nodiscard]] std::uint32_t errors() const { return decoder_.counters().errors() + too_long_; }
  [[nodiscard]] std::uint16_t max_chunk() const { return wire::kSerialChunkBytes; }

 private:
  bool queue(std::span<const std::uint8_t> packet, std::size_t keep_free, std::uint32_t now_ms) {
    flush(now_ms);
    const std::size_t need = wire::serial_frame_max_bytes(packet.size());
    if (kTxBytes - tx_size_ < need + keep_free && tx_at_ > 0) {
      std::memmove(tx_, tx_ + tx_at_, tx_size_ - tx_at_);
      tx_size_ -= tx_at_;
      tx_at_ = 0;
    }
    if (kTxBytes - tx_size_ < need + keep_free) return false;
    const auto n = wire::encode_serial_frame(packet, std::span<std::uint8_t>(tx_ + tx_size_, kTxBytes - tx_size_));
    if (!n) return false;
    tx_size_ += *n;
    flush(now_ms);
    return true;
  }

  Link& link_;
  std::uint8_t rx_frame_[kRxFrameBytes];
  wire::SerialFrameDecoder decoder_;
  std::uint32_t too_long_ = 0;  // frames that decoded to a packet longer than the receiver takes
  std::uint8_t staged_[64];
  std::size_t staged_size_ = 0;
  std::size_t staged_at_ = 0;
  std::uint8_t tx_[kTxBytes];
  std::size_t tx_size_ = 0;
  std::size_t tx_at_ = 0;
};

}  // namespace turner::firmware

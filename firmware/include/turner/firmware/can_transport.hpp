// The Transport over a CAN controller: request and reply packets in ISO-TP between
// kCanHostToDeviceId and kCanDeviceToHostId, telemetry as single frames (one per arm and
// joint, wire/telemetry.hpp). Flow control and packet frames go to the bus before
// telemetry frames, so an upload never waits behind a telemetry burst; telemetry that does
// not fit the frame queue is dropped whole.
//
// Memory: kMaxPacketBytes + kTxPacketBytes + 64 frames (16 B each) inside the object.
#pragma once

#include <cstring>

#include "turner/firmware/transport.hpp"
#include "turner/hal/can_link.hpp"
#include "turner/wire/isotp.hpp"

namespace turner::firmware {

template <hal::CanLink Link>
class CanTransport {
 public:
  static constexpr std::size_t kTxPacketBytes = 256;
  static constexpr std::size_t kQueueFrames = 64;

  explicit CanTransport(Link& link)
      : link_(link), channel_(wire::kCanDeviceToHostId, wire::kCanHostToDeviceId, rx_packet_, tx_packet_) {}

  std::size_t receive(std::span<std::uint8_t> in, std::uint32_t now_ms) {
    channel_.poll(now_ms);
    wire::CanFrame frame;
    while (link_.receive(frame)) {
      if (channel_.on_frame(frame, now_ms) == wire::IsoTpEvent::packet_ready) {
        const std::span<const std::uint8_t> p = channel_.packet();
        if (p.size() > in.size()) continue;
        std::memcpy(in.data(), p.data(), p.size());
        flush(now_ms);  // flow control of a packet that started in this call
        return p.size();
      }
      flush(now_ms);
    }
    return 0;
  }

  bool send(std::span<const std::uint8_t> packet, std::uint32_t now_ms) {
    if (!channel_.send(packet)) return false;
    flush(now_ms);
    return true;
  }

  bool send_telemetry(const wire::TelemetrySample& sample, std::uint32_t now_ms) {
    const std::uint32_t frames = wire::can_telemetry_frames(sample.has_leader);
    if (kQueueFrames - queued_ < frames) {
      flush(now_ms);
      if (kQueueFrames - queued_ < frames) return false;
    }
    for (std::uint32_t k = 0; k < frames; ++k) {
      queue_[(head_ + queued_) % kQueueFrames] = wire::can_telemetry_frame(sample, k);
      ++queued_;
    }
    flush(now_ms);
    return true;
  }

  void flush(std::uint32_t now_ms) {
    while (const auto f = channel_.next_frame(now_ms)) {
      if (!link_.send(*f)) return;
      channel_.frame_sent(now_ms);
    }
    while (queued_ > 0 && link_.send(queue_[head_])) {
      head_ = (head_ + 1) % kQueueFrames;
      --queued_;
    }
  }

  [[nodiscard]] std::uint32_t errors() const { return channel_.counters().errors; }
  [[nodiscard]] std::uint16_t max_chunk() const { return wire::kCanChunkBytes; }

 private:
  Link& link_;
  std::uint8_t rx_packet_[wire::kMaxPacketBytes];
  std::uint8_t tx_packet_[kTxPacketBytes];
  wire::IsoTpChannel channel_;
  wire::CanFrame queue_[kQueueFrames];
  std::size_t head_ = 0;
  std::size_t queued_ = 0;
};

}  // namespace turner::firmware

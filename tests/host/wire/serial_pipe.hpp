// The device's serial link in a test: the packets a DeviceRig queues are framed as a host frames
// them (wire/serial_frame.hpp) and go through the firmware's SerialTransport byte by byte over
// an in-memory line; what the device sends back is unframed into replies and telemetry. A host
// that stops reading (host_reads = false) leaves the bytes on the device, as a pseudo-terminal
// that nobody reads does.
#pragma once

#include <deque>
#include <limits>
#include <vector>

#include "turner/firmware/serial_transport.hpp"
#include "turner/wire/messages.hpp"
#include "turner/wire/serial_frame.hpp"

namespace turner::testing {

// Both directions of the line as bytes.
struct ByteLine {
  std::vector<std::uint8_t> to_device;
  std::size_t read_at = 0;
  std::vector<std::uint8_t> to_host;
  bool host_reads = true;

  std::size_t read(std::span<std::uint8_t> in) {
    const std::size_t n = std::min(in.size(), to_device.size() - read_at);
    std::copy_n(to_device.begin() + static_cast<std::ptrdiff_t>(read_at), n, in.begin());
    read_at += n;
    return n;
  }
  std::size_t write(std::span<const std::uint8_t> out) {
    if (!host_reads) return 0;
    to_host.insert(to_host.end(), out.begin(), out.end());
    return out.size();
  }
};
static_assert(hal::ByteLink<ByteLine>);

struct SerialPipe {
  std::deque<std::vector<std::uint8_t>> to_device;  // packets, framed when the device reads
  std::deque<std::vector<std::uint8_t>> to_host;    // reply packets
  std::vector<wire::TelemetrySample> telemetry;
  ByteLine line;
  firmware::SerialTransport<ByteLine> device{line};

  std::size_t receive(std::span<std::uint8_t> in, std::uint32_t now_ms) {
    for (; !to_device.empty(); to_device.pop_front()) {
      std::vector<std::uint8_t> frame(wire::serial_frame_max_bytes(to_device.front().size()));
      frame.resize(*wire::encode_serial_frame(to_device.front(), frame));
      line.to_device.insert(line.to_device.end(), frame.begin(), frame.end());
    }
    return device.receive(in, now_ms);
  }
  bool send(std::span<const std::uint8_t> packet, std::uint32_t now_ms) { return collect(device.send(packet, now_ms)); }
  bool send_telemetry(const wire::TelemetrySample& s, std::uint32_t now_ms) {
    return collect(device.send_telemetry(s, now_ms));
  }
  void flush(std::uint32_t now_ms) {
    device.flush(now_ms);
    collect(true);
  }
  [[nodiscard]] std::uint32_t errors() const { return device.errors(); }
  [[nodiscard]] std::uint16_t max_chunk() const { return device.max_chunk(); }

 private:
  bool collect(bool result) {
    for (const std::uint8_t b : line.to_host) {
      const wire::SerialFrameDecoder::Result r = decoder_.push(b);
      if (r.packet.size() < 2) continue;
      const std::span<const std::uint8_t> message = r.packet.subspan(1);
      if (wire::message_type(message) == wire::MessageType::telemetry) {
        telemetry.push_back(*wire::decode_telemetry(message));
      } else {
        to_host.emplace_back(r.packet.begin(), r.packet.end());
      }
    }
    line.to_host.clear();
    return result;
  }

  std::vector<std::uint8_t> frame_buffer_ = std::vector<std::uint8_t>(wire::kMaxSerialFrameBytes);
  wire::SerialFrameDecoder decoder_{frame_buffer_};
};

}  // namespace turner::testing

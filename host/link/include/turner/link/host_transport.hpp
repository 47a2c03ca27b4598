// The host's end of a device link, whatever carries it: reply packets ([sequence][message])
// are returned to the caller that waits for them; telemetry that arrives meanwhile goes to
// the telemetry sink, so commands can be issued while samples stream. Counts the bytes on the
// wire (frames as sent, CAN data fields) so that the protocol's efficiency can be stated.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "turner/wire/telemetry.hpp"

namespace turner::link {

struct WireCounters {
  std::uint64_t packet_bytes_out = 0;  // packets handed to the link
  std::uint64_t wire_bytes_out = 0;    // what they took on the wire
  std::uint64_t wire_bytes_in = 0;
  std::uint64_t frames_out = 0;  // CAN frames (0 on serial)
  std::uint64_t frames_in = 0;
  std::uint64_t bad_frames_in = 0;  // dropped by CRC, stuffing or ISO-TP
};

class HostTransport {
 public:
  using TelemetrySink = std::function<void(const wire::TelemetrySample&)>;

  virtual ~HostTransport() = default;
  // Throws std::runtime_error saying what failed and what to check.
  virtual void send(std::span<const std::uint8_t> packet) = 0;
  // The next packet that is not telemetry, or nothing after timeout.
  virtual std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) = 0;
  // "serial /dev/pts/3 at 921600 baud", "CAN vcan0"
  [[nodiscard]] virtual std::string name() const = 0;
  // The upload chunk this link is made for.
  [[nodiscard]] virtual std::size_t chunk_bytes() const = 0;

  void set_telemetry_sink(TelemetrySink sink) { sink_ = std::move(sink); }
  [[nodiscard]] const WireCounters& counters() const { return counters_; }

 protected:
  void deliver(const wire::TelemetrySample& s) {
    if (sink_) sink_(s);
  }
  WireCounters counters_;

 private:
  TelemetrySink sink_;
};

}  // namespace turner::link

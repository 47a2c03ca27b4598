// The host's CAN link (SocketCAN): an ISO-TP socket for request and reply packets
// (kCanHostToDeviceId → device, kCanDeviceToHostId ← device), and a raw socket that takes the
// device's telemetry frames and, seeing every frame on the bus, counts the wire bytes of both
// directions.
#pragma once

#include "turner/link/host_transport.hpp"
#include "turner/wire/protocol.hpp"

namespace turner::link {

class CanTransport final : public HostTransport {
 public:
  // Throws std::runtime_error, one line: no AF_CAN in this kernel, no ISO-TP, no such
  // interface, the interface down.
  explicit CanTransport(const std::string& interface);
  ~CanTransport() override;

  void send(std::span<const std::uint8_t> packet) override;
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string name() const override { return "CAN " + interface_; }
  [[nodiscard]] std::size_t chunk_bytes() const override { return wire::kCanChunkBytes; }
  // Telemetry samples missing a frame.
  [[nodiscard]] std::uint32_t incomplete_samples() const;

 private:
  void drain_raw();

  std::string interface_;
  int raw_ = -1;
  int isotp_ = -1;
  wire::CanTelemetryAssembler assembler_;
};

}  // namespace turner::link

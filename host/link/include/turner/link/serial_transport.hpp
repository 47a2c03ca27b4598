// The host's serial link (libserial): a UART, or the pseudo-terminal of a SIL device or of
// QEMU's -serial pty, opened exclusively, 8N1 raw, framed as wire/serial_frame.hpp says.
#pragma once

#include <deque>
#include <memory>

#include "turner/link/host_transport.hpp"
#include "turner/wire/serial_frame.hpp"

namespace LibSerial {
class SerialPort;
}

namespace turner::link {

class SerialTransport final : public HostTransport {
 public:
  // Throws std::runtime_error, one line: no such device, busy, not a serial port, an
  // unsupported baud rate.
  SerialTransport(const std::string& path, int baud);
  ~SerialTransport() override;

  void send(std::span<const std::uint8_t> packet) override;
  std::optional<std::vector<std::uint8_t>> receive(std::chrono::milliseconds timeout) override;
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] std::size_t chunk_bytes() const override { return wire::kSerialChunkBytes; }

 private:
  void take(std::span<const std::uint8_t> bytes);

  std::string path_;
  int baud_;
  std::unique_ptr<LibSerial::SerialPort> port_;
  std::vector<std::uint8_t> frame_buffer_;
  wire::SerialFrameDecoder decoder_;
  std::deque<std::vector<std::uint8_t>> replies_;
};

}  // namespace turner::link

#include "turner/link/open_link.hpp"

#include <stdexcept>

#include "turner/link/can_transport.hpp"
#include "turner/link/serial_transport.hpp"

namespace turner::link {

void add_link_options(CLI::App& command, LinkOptions& options) {
  auto* serial = command.add_option("--serial", options.serial, "the device's serial port or pseudo-terminal");
  command
      .add_option("--baud", options.baud, "serial baud rate (default 921600: 500 Hz telemetry needs 460800 or more)")
      ->needs(serial);
  auto* can = command.add_option("--can", options.can, "the device's SocketCAN interface (e.g. can0, vcan0)");
  serial->excludes(can);
}

std::unique_ptr<HostTransport> open_link(const LinkOptions& options) {
  if (!options.serial.empty()) return std::make_unique<SerialTransport>(options.serial, options.baud);
  if (!options.can.empty()) return std::make_unique<CanTransport>(options.can);
  throw std::invalid_argument("no device link given: add --serial PATH or --can IFACE");
}

}  // namespace turner::link

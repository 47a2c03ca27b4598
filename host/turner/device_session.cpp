#include "device_session.hpp"

#include <fmt/core.h>

namespace turner::cli {

DeviceSession open_session(const link::LinkOptions& options) {
  DeviceSession s;
  s.transport = link::open_link(options);
  s.client = std::make_unique<link::DeviceClient>(*s.transport);
  s.hello = s.client->hello();
  return s;
}

std::string model_line(const wire::ModelIdentity& m) {
  if (!m.present) return "none (flash one with 'turner flash MODEL')";
  return fmt::format("{} x {}, {} bytes, CRC-32 {:08x}, slot {}, generation {}, {}, self-test max error {:.3g}",
                     m.layers, m.units, m.bytes, m.crc, m.slot, m.generation,
                     m.confirmed ? "confirmed" : "on probation", m.self_test_error);
}

}  // namespace turner::cli

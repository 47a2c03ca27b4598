#include "turner/hal/dynamixel/crc16.hpp"

#include <array>

namespace turner::hal::dynamixel {
namespace {

constexpr std::array<std::uint16_t, 256> make_table() {
  std::array<std::uint16_t, 256> t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t r = b << 8;
    for (int k = 0; k < 8; ++k) r = (r & 0x8000u) != 0 ? (r << 1) ^ 0x8005u : r << 1;
    t[b] = static_cast<std::uint16_t>(r);
  }
  return t;
}

}  // namespace

const std::array<std::uint16_t, 256> kCrc16Table = make_table();

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes) crc = crc16_byte(crc, b);
  return crc;
}

}  // namespace turner::hal::dynamixel

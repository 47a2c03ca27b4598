#include "turner/hal/dynamixel/crc16.hpp"

#include <array>

namespace turner::hal::dynamixel {
namespace {

// One table entry per leading byte: 512 bytes of flash for an eighth of the bitwise work,
// which matters at 3 Mbit/s (two buses, ~460 bytes a period).
constexpr std::array<std::uint16_t, 256> make_table() {
  std::array<std::uint16_t, 256> t{};
  for (std::uint32_t b = 0; b < 256; ++b) {
    std::uint32_t r = b << 8;
    for (int k = 0; k < 8; ++k) r = (r & 0x8000u) != 0 ? (r << 1) ^ 0x8005u : r << 1;
    t[b] = static_cast<std::uint16_t>(r);
  }
  return t;
}

constexpr std::array<std::uint16_t, 256> kTable = make_table();

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes) {
    const auto index = static_cast<std::uint8_t>((crc >> 8) ^ b);
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[index]);
  }
  return crc;
}

}  // namespace turner::hal::dynamixel

// The CRC of Dynamixel Protocol 2.0 packets: CRC-16 with polynomial 0x8005, initial value 0,
// no reflection, no final XOR (the "CRC-16/BUYPASS" of catalogues), over every byte of the
// packet as sent (header and stuffing included) up to the CRC field.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace turner::hal::dynamixel {

// One entry per leading byte: 512 bytes of flash for an eighth of the bitwise work.
extern const std::array<std::uint16_t, 256> kCrc16Table;

// One byte more: what the decoder does for every byte it receives, so it is inline.
inline std::uint16_t crc16_byte(std::uint16_t crc, std::uint8_t b) {
  return static_cast<std::uint16_t>((crc << 8) ^ kCrc16Table[static_cast<std::uint8_t>((crc >> 8) ^ b)]);
}

// Continues a CRC over more bytes: crc16(b, crc16(a)) == crc16(a ++ b).
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

}  // namespace turner::hal::dynamixel

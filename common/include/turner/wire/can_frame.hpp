// A classic CAN data frame (11-bit identifier, up to 8 data bytes), as both ends build and
// read it; the HAL's CAN link and the host's SocketCAN socket carry exactly this.
#pragma once

#include <array>
#include <cstdint>

namespace turner::wire {

struct CanFrame {
  std::uint32_t id = 0;
  std::uint8_t dlc = 0;
  std::array<std::uint8_t, 8> data{};
};

// Bits on the bus of one classic frame with an 11-bit identifier: start, identifier, RTR,
// IDE, r0, DLC, data, CRC-15, CRC delimiter, ACK slot and delimiter, end of frame, and the
// three-bit intermission. Bit stuffing adds up to one bit per four over the stuffed part
// (start of frame to the end of the CRC: 34 + 8·dlc bits).
constexpr std::uint32_t can_frame_bits(std::uint32_t dlc) { return 47 + 8 * dlc; }
constexpr std::uint32_t can_frame_bits_worst_stuffing(std::uint32_t dlc) {
  return can_frame_bits(dlc) + (34 + 8 * dlc - 1) / 4;
}

}  // namespace turner::wire

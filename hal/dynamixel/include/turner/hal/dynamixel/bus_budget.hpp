// What one period's bus cycle costs on the wire, from the packet sizes: Sync Read out, one
// status per servo back (each after its Return Delay Time), Sync Write out; 10 bits a byte
// (start, 8 data, stop). Stuffing is left out: it needs FF FF FD in the data, which the
// angles, velocities and currents of a working arm do not produce.
#pragma once

#include <cstddef>
#include <cstdint>

#include "turner/hal/dynamixel/control_table.hpp"
#include "turner/hal/dynamixel/packet.hpp"

namespace turner::hal::dynamixel {

struct BusBudget {
  std::uint32_t bytes_out = 0;
  std::uint32_t bytes_in = 0;
  std::uint32_t wire_us = 0;          // the bytes at the baud rate
  std::uint32_t return_delay_us = 0;  // the servos' waits before answering
  [[nodiscard]] std::uint32_t total_us() const { return wire_us + return_delay_us; }
};

constexpr BusBudget bus_budget(std::size_t servos, std::uint32_t baud, std::uint32_t return_delay_us) {
  BusBudget b;
  const std::size_t sync_read = packet_bytes(4 + servos);
  const std::size_t sync_write = packet_bytes(4 + 3 * servos);
  const std::size_t status = packet_bytes(1 + address::present_block_bytes);
  b.bytes_out = static_cast<std::uint32_t>(sync_read + sync_write);
  b.bytes_in = static_cast<std::uint32_t>(servos * status);
  b.wire_us = static_cast<std::uint32_t>(
      (static_cast<std::uint64_t>(b.bytes_out + b.bytes_in) * 10u * 1'000'000u + baud - 1) / baud);
  b.return_delay_us = static_cast<std::uint32_t>(servos) * return_delay_us;
  return b;
}

}  // namespace turner::hal::dynamixel

// The CMSDK APB UART of the MPS2 boards (UART0 is the one QEMU's -serial connects), as a
// ByteLink. The UART has a one-byte buffer each way and no FIFO, so read() and write() move
// bytes only while the buffer allows and return at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::hal::cortex_m {

inline constexpr std::uintptr_t kMps2Uart0 = 0x40004000u;
// UART1 and UART2: the Dynamixel buses of the device image (QEMU's second and third -serial).
inline constexpr std::uintptr_t kMps2Uart1 = 0x40005000u;
inline constexpr std::uintptr_t kMps2Uart2 = 0x40006000u;

class CmsdkUart {
 public:
  explicit CmsdkUart(std::uintptr_t base) : base_(base) {}

  // Enables both directions. bauddiv: the peripheral clock divided by the baud rate, at
  // least 16 (QEMU moves bytes as fast as its character device takes them regardless).
  void start(std::uint32_t bauddiv);

  std::size_t read(std::span<std::uint8_t> in);
  std::size_t write(std::span<const std::uint8_t> out);

 private:
  std::uintptr_t base_;
};

}  // namespace turner::hal::cortex_m

#include "turner/hal/cortex_m/cmsdk_uart.hpp"

#include "turner/hal/byte_link.hpp"

namespace turner::hal::cortex_m {
namespace {

struct Registers {
  volatile std::uint32_t data;
  volatile std::uint32_t state;  // bit 0 TX buffer full, bit 1 RX buffer full
  volatile std::uint32_t ctrl;   // bit 0 TX enable, bit 1 RX enable
  volatile std::uint32_t intstatus;
  volatile std::uint32_t bauddiv;
};

constexpr std::uint32_t kTxFull = 1u << 0;
constexpr std::uint32_t kRxFull = 1u << 1;
constexpr std::uint32_t kTxEnable = 1u << 0;
constexpr std::uint32_t kRxEnable = 1u << 1;

Registers& at(std::uintptr_t base) { return *reinterpret_cast<Registers*>(base); }

}  // namespace

void CmsdkUart::start(std::uint32_t bauddiv) {
  Registers& r = at(base_);
  r.ctrl = 0;
  r.bauddiv = bauddiv < 16 ? 16 : bauddiv;
  r.ctrl = kTxEnable | kRxEnable;
}

std::size_t CmsdkUart::read(std::span<std::uint8_t> in) {
  Registers& r = at(base_);
  std::size_t n = 0;
  while (n < in.size() && (r.state & kRxFull) != 0) in[n++] = static_cast<std::uint8_t>(r.data);
  return n;
}

std::size_t CmsdkUart::write(std::span<const std::uint8_t> out) {
  Registers& r = at(base_);
  std::size_t n = 0;
  while (n < out.size() && (r.state & kTxFull) == 0) r.data = out[n++];
  return n;
}

static_assert(ByteLink<CmsdkUart>);

}  // namespace turner::hal::cortex_m

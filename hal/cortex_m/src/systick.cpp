#include "turner/hal/cortex_m/systick.hpp"

namespace turner::hal::cortex_m::systick {
namespace {

struct Registers {
  volatile std::uint32_t control;  // SYST_CSR
  volatile std::uint32_t reload;   // SYST_RVR
  volatile std::uint32_t current;  // SYST_CVR
};

Registers& registers() { return *reinterpret_cast<Registers*>(0xE000E010u); }

constexpr std::uint32_t kEnable = 1u << 0;
constexpr std::uint32_t kInterrupt = 1u << 1;
constexpr std::uint32_t kProcessorClock = 1u << 2;

void start(std::uint32_t reload, std::uint32_t flags) {
  Registers& r = registers();
  r.control = 0;
  r.reload = reload & kMask;
  r.current = 0;  // any write clears the counter; it reloads on the next clock
  r.control = kEnable | kProcessorClock | flags;
}

}  // namespace

void start_free_running() { start(kMask, 0); }

void start_periodic(std::uint32_t period_counts) { start(period_counts - 1, kInterrupt); }

void stop() { registers().control = 0; }

std::uint32_t now() { return registers().current; }

}  // namespace turner::hal::cortex_m::systick

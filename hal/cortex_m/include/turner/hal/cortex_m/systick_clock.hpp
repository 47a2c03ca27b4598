// The scheduler's tick clock on the boards: SysTick interrupts every 2 ms and counts
// periods; within a period the down-counter gives the microseconds.
#pragma once

#include <cstdint>

#include "turner/hal/cortex_m/systick.hpp"

namespace turner::hal::cortex_m {

class SysTickClock {
 public:
  static constexpr std::uint32_t kPeriodCounts = systick::kClock_Hz / 500;
  static constexpr std::uint32_t kCountsPerUs = systick::kClock_Hz / 1'000'000;

  // Starts the 2 ms interrupt; the application's SysTick_Handler calls on_interrupt().
  void start() { systick::start_periodic(kPeriodCounts); }
  void on_interrupt() { periods_ = periods_ + 1; }

  [[nodiscard]] std::uint32_t periods() const { return periods_; }
  [[nodiscard]] std::uint32_t now_us() const {
    // The interrupt may land between the two reads: read the count until it is stable.
    for (;;) {
      const std::uint32_t before = periods_;
      const std::uint32_t counts = kPeriodCounts - 1 - systick::now();
      if (periods_ == before) return before * 2000u + counts / kCountsPerUs;
    }
  }

 private:
  volatile std::uint32_t periods_ = 0;
};

}  // namespace turner::hal::cortex_m

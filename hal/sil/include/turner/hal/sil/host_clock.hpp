// The SIL device's tick clock: 2 ms periods and microseconds of the host's monotonic clock
// since start.
#pragma once

#include <chrono>
#include <cstdint>

namespace turner::hal::sil {

class HostClock {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::microseconds kPeriod{2000};

  HostClock() : start_(Clock::now()) {}

  [[nodiscard]] std::uint32_t periods() const { return static_cast<std::uint32_t>((Clock::now() - start_) / kPeriod); }
  [[nodiscard]] std::uint32_t now_us() const {
    return static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start_).count());
  }
  // When period k begins.
  [[nodiscard]] Clock::time_point period_start(std::uint32_t k) const { return start_ + k * kPeriod; }

 private:
  Clock::time_point start_;
};

}  // namespace turner::hal::sil

// Time as the scheduler sees it: the number of 2 ms control periods begun since start (a
// timer interrupt on a board, the host clock in the SIL) and a microsecond clock to measure
// how long a tick took.
#pragma once

#include <concepts>
#include <cstdint>

namespace turner::hal {

template <typename T>
concept TickClock = requires(const T clock) {
  { clock.periods() } -> std::same_as<std::uint32_t>;
  // Wraps after 2^32 µs (71 minutes): use differences only.
  { clock.now_us() } -> std::same_as<std::uint32_t>;
};

}  // namespace turner::hal

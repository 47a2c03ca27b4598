// The core's 24-bit SysTick timer, clocked by the processor clock.
//
// Under QEMU with -icount shift=0 one instruction takes 1 ns of virtual time and the MPS2
// boards' 25 MHz clock advances SysTick once per 40 instructions, exactly repeatably: the
// on-target benchmarks count instructions with it (DESIGN.md §3).
#pragma once

#include <cstdint>

namespace turner::hal::cortex_m::systick {

inline constexpr std::uint32_t kClock_Hz = 25'000'000;
inline constexpr std::uint32_t kInstructionsPerCountUnderIcount0 = 40;
inline constexpr std::uint32_t kMask = 0x00FF'FFFF;

// Counts down from 2^24 − 1 and wraps, without interrupts.
void start_free_running();

// Interrupts every period_counts clock counts (SysTick_Handler).
void start_periodic(std::uint32_t period_counts);

void stop();

// The current (down-counting) value.
std::uint32_t now();

// Counts from start to end, for intervals shorter than one wrap (2^24 counts).
constexpr std::uint32_t elapsed(std::uint32_t start, std::uint32_t end) { return (start - end) & kMask; }

}  // namespace turner::hal::cortex_m::systick

#include "turner/hal/cortex_m/stack_watermark.hpp"

#include <cstdint>

extern "C" {
extern std::uint32_t __stack_bottom[];
extern std::uint32_t __stack_top[];
}

namespace turner::hal::cortex_m {
namespace {

constexpr std::uint32_t kPaint = 0x5A17C0DEu;

}  // namespace

void paint_stack() {
  // Everything below the current stack pointer (less a margin for this call) is unused.
  std::uint32_t* sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = __stack_bottom; p < sp - 16; ++p) *p = kPaint;
}

std::size_t stack_used_bytes() {
  const std::uint32_t* p = __stack_bottom;
  while (p < __stack_top && *p == kPaint) ++p;
  return static_cast<std::size_t>(__stack_top - p) * sizeof(std::uint32_t);
}

std::size_t stack_size_bytes() {
  return static_cast<std::size_t>(__stack_top - __stack_bottom) * sizeof(std::uint32_t);
}

}  // namespace turner::hal::cortex_m

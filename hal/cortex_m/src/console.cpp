#include "turner/hal/console.hpp"

#include "turner/hal/cortex_m/semihosting.hpp"

namespace turner::hal {

void console_write(std::span<const char> text) { cortex_m::semihost_write(text); }

}  // namespace turner::hal

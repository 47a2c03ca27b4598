// Text output for test and benchmark programs that run unchanged on the host and on a
// Cortex-M under QEMU: standard output on the host, semihosting on the target. The backend
// is chosen at link time (hal/host or hal/cortex_m).
#pragma once

#include <span>

namespace turner::hal {

void console_write(std::span<const char> text);

}  // namespace turner::hal

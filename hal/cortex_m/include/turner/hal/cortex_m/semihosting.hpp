// ARM semihosting (the debugger's, here QEMU's, console and exit) for on-target runs.
// Each call traps to the host and is slow: for test and benchmark output, not the loop.
#pragma once

#include <span>

namespace turner::hal::cortex_m {

// Writes text to the host's standard output.
void semihost_write(std::span<const char> text);

// Ends the emulation: exit status 0 for success, 1 otherwise (QEMU's mapping of the
// semihosting stop reasons on 32-bit ARM).
[[noreturn]] void semihost_exit(bool success);

}  // namespace turner::hal::cortex_m

// The main stack's high-water mark, measured: the reset code fills the unused stack with a
// pattern, and the deepest word no longer holding it is the most the stack has been used.
// It complements the static worst case from -fstack-usage, which cannot see through
// indirect calls.
#pragma once

#include <cstddef>

namespace turner::hal::cortex_m {

// Called once by the reset handler, before main.
void paint_stack();

// Bytes of the main stack used so far, and its size.
std::size_t stack_used_bytes();
std::size_t stack_size_bytes();

}  // namespace turner::hal::cortex_m

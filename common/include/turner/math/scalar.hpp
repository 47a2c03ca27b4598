// Float helpers that compile to single instructions on both targets and need no libm:
// common/ links on a bare Cortex-M without the C math library.
#pragma once

namespace turner::math {

constexpr bool is_finite(float x) { return __builtin_isfinite(x); }
constexpr float abs(float x) { return __builtin_fabsf(x); }
constexpr float clamp(float x, float lo, float hi) { return x < lo ? lo : (x > hi ? hi : x); }

// e^x for the few filter poles computed at configuration time (not in the loop). Range
// reduction by ln 2 and a degree-7 Taylor series: relative error below 2e-7 for |x| ≤ 80.
float exp(float x);

// sin(x) computed the same way on every target, bit for bit, so that the host and the
// Cortex-M builds of the gravity terms of eqs. (19) and (21) agree exactly (libm's
// implementations differ between glibc and newlib). Absolute error below 2e-7 for
// |x| ≤ 1000; NaN outside ±1e5 or for non-finite input.
float sin(float x);

}  // namespace turner::math

// σ and tanh of a Q3.12 pre-activation as Q15, from 513-point tables over [−8, 8] with
// linear interpolation between points 1/32 apart. Worst interpolation error: 1.2e-5 for σ,
// 9.4e-5 for tanh (h²/8 · max|f''|); beyond ±8 both are within 3.4e-4 of their limits.
// The tables are computed by the compiler, so every target holds the same 2 KiB.
#pragma once

#include <cstdint>

namespace turner::nn::fixed {

std::int16_t sigmoid_q15(std::int16_t x_q12);
std::int16_t tanh_q15(std::int16_t x_q12);

}  // namespace turner::nn::fixed

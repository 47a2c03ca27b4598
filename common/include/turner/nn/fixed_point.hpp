// The fixed-point formats of the quantised LSTM and the integer operations on them. Every
// operation is exact integer arithmetic with round-half-up, so the host and the Cortex-M
// builds give the same bits.
//   activations (layer inputs, h, σ and tanh outputs)  int16 Q0.15
//   gate pre-activations (LUT inputs)                   int16 Q3.12, ±8
//   cell state c                                        int16 Q(15−F).F, F per layer
//   weights                                             int8, one scale per gate row
#pragma once

#include <cstdint>

namespace turner::nn::fixed {

inline constexpr int kActivationFracBits = 15;
inline constexpr int kGateFracBits = 12;
inline constexpr std::int32_t kWeightMax = 127;  // symmetric: −128 is never used
inline constexpr int kMinCellFracBits = 8;
inline constexpr int kMaxCellFracBits = 15;
// Row multipliers are m · 2^−shift with m in [2^30, 2^31) and shift ≥ 33, i.e. scales below
// 1/4 per accumulator step (a row's largest weight below 254; trained rows are far below):
// the product's high word then needs one more right shift of at least 1 (requantize).
inline constexpr int kMinShift = 33;
inline constexpr int kMaxShift = 62;
// |bias| ≤ 4096 in Q3.12 units keeps bias + requantised accumulator inside int32.
inline constexpr std::int32_t kMaxBiasQ12 = 1 << 24;

constexpr std::int16_t saturate16(std::int64_t v) {
  return static_cast<std::int16_t>(v > 32767 ? 32767 : (v < -32768 ? -32768 : v));
}
// One SSAT instruction on the Cortex-M.
constexpr std::int16_t saturate16(std::int32_t v) {
  return static_cast<std::int16_t>(v > 32767 ? 32767 : (v < -32768 ? -32768 : v));
}

// v · 2^−s rounded half up; s ≥ 1. The 32-bit form is for products of two Q15 values,
// which fit; on the Cortex-M it saves the 64-bit sequence.
constexpr std::int64_t rounding_shift(std::int64_t v, int s) { return (v + (std::int64_t{1} << (s - 1))) >> s; }
constexpr std::int32_t rounding_shift32(std::int32_t v, int s) { return (v + (std::int32_t{1} << (s - 1))) >> s; }

// A weight row's accumulator in the Q3.12 gate domain: acc · multiplier · 2^−shift, as the
// rounded high word of the 64-bit product (SMULL and a carry) and a rounded 32-bit shift:
// two roundings, each half up, identical on every target.
constexpr std::int32_t requantize(std::int32_t acc, std::int32_t multiplier, int shift) {
  const std::int64_t product = static_cast<std::int64_t>(acc) * multiplier;
  const auto high = static_cast<std::int32_t>((product + (std::int64_t{1} << 31)) >> 32);
  return rounding_shift32(high, shift - 32);
}

// Q15 × Q15 → Q15.
constexpr std::int16_t multiply_q15(std::int16_t a, std::int16_t b) {
  return saturate16(rounding_shift32(static_cast<std::int32_t>(a) * b, 15));
}

// A value of frac_bits fractional bits moved to to_frac_bits, saturating.
constexpr std::int16_t rescale(std::int32_t v, int frac_bits, int to_frac_bits) {
  if (frac_bits > to_frac_bits) return saturate16(rounding_shift32(v, frac_bits - to_frac_bits));
  return saturate16(static_cast<std::int64_t>(v) << (to_frac_bits - frac_bits));
}

}  // namespace turner::nn::fixed

// σ and tanh of a Q3.12 pre-activation as Q15, from 513-point tables over [−8, 8] with
// linear interpolation between points 1/32 apart. Worst interpolation error: 1.2e-5 for σ,
// 9.4e-5 for tanh (h²/8 · max|f''|); beyond ±8 both are within 3.4e-4 of their limits.
// The tables are computed by the compiler, so every target holds the same 2 KiB; the
// lookups are inline because the gate loop calls them five times per unit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace turner::nn::fixed {
namespace tables {

inline constexpr std::size_t kIntervals = 512;
inline constexpr int kFracBits = 7;  // 65536 input codes / 512 intervals
using Table = std::array<std::int16_t, kIntervals + 1>;

consteval Table make(bool sigmoid) {
  Table table{};
  for (std::size_t k = 0; k <= kIntervals; ++k) {
    const double x = -8.0 + 16.0 * static_cast<double>(k) / kIntervals;
    const double y = sigmoid ? 1.0 / (1.0 + __builtin_exp(-x)) : __builtin_tanh(x);
    const double scaled = y * 32768.0;
    const double rounded = scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5;
    const double clamped = rounded > 32767.0 ? 32767.0 : (rounded < -32767.0 ? -32767.0 : rounded);
    table[k] = static_cast<std::int16_t>(clamped);
  }
  return table;
}

inline constexpr Table kSigmoid = make(true);
inline constexpr Table kTanh = make(false);

inline std::int16_t interpolate(const Table& table, std::int16_t x_q12) {
  const auto code = static_cast<std::uint32_t>(static_cast<std::int32_t>(x_q12) + 32768);
  const std::uint32_t k = code >> kFracBits;
  const auto frac = static_cast<std::int32_t>(code & ((1u << kFracBits) - 1u));
  const std::int32_t y0 = table[k];
  const std::int32_t dy = table[k + 1] - y0;
  return static_cast<std::int16_t>(y0 + ((dy * frac + (1 << (kFracBits - 1))) >> kFracBits));
}

}  // namespace tables

inline std::int16_t sigmoid_q15(std::int16_t x_q12) { return tables::interpolate(tables::kSigmoid, x_q12); }
inline std::int16_t tanh_q15(std::int16_t x_q12) { return tables::interpolate(tables::kTanh, x_q12); }

}  // namespace turner::nn::fixed

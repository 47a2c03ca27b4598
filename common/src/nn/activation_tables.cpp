#include "turner/nn/activation_tables.hpp"

#include <array>
#include <cstddef>

namespace turner::nn::fixed {
namespace {

constexpr std::size_t kIntervals = 512;
constexpr int kFracBits = 7;  // 65536 input codes / 512 intervals
constexpr double kStep = 16.0 / kIntervals;

enum class Function { sigmoid, tanh };

consteval std::array<std::int16_t, kIntervals + 1> make_table(Function f) {
  std::array<std::int16_t, kIntervals + 1> table{};
  for (std::size_t k = 0; k <= kIntervals; ++k) {
    const double x = -8.0 + kStep * static_cast<double>(k);
    const double y = f == Function::sigmoid ? 1.0 / (1.0 + __builtin_exp(-x)) : __builtin_tanh(x);
    const double scaled = y * 32768.0;
    const double rounded = scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5;
    const double clamped = rounded > 32767.0 ? 32767.0 : (rounded < -32767.0 ? -32767.0 : rounded);
    table[k] = static_cast<std::int16_t>(clamped);
  }
  return table;
}

constexpr std::array<std::int16_t, kIntervals + 1> kSigmoid = make_table(Function::sigmoid);
constexpr std::array<std::int16_t, kIntervals + 1> kTanh = make_table(Function::tanh);

std::int16_t interpolate(const std::array<std::int16_t, kIntervals + 1>& table, std::int16_t x_q12) {
  const auto code = static_cast<std::uint32_t>(static_cast<std::int32_t>(x_q12) + 32768);
  const std::uint32_t k = code >> kFracBits;
  const auto frac = static_cast<std::int32_t>(code & ((1u << kFracBits) - 1u));
  const std::int32_t y0 = table[k];
  const std::int32_t dy = table[k + 1] - y0;
  return static_cast<std::int16_t>(y0 + ((dy * frac + (1 << (kFracBits - 1))) >> kFracBits));
}

}  // namespace

std::int16_t sigmoid_q15(std::int16_t x_q12) { return interpolate(kSigmoid, x_q12); }
std::int16_t tanh_q15(std::int16_t x_q12) { return interpolate(kTanh, x_q12); }

}  // namespace turner::nn::fixed

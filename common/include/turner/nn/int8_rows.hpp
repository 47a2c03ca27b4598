// Dot products of R int8 weight rows with one int16 vector: the inner loop of the quantised
// model (R = 4: a unit's four gate rows; R = 1: output rows).
//
// Weight layout, chosen so that the Cortex-M DSP extension does four rows × four columns in
// 2 loads of activations, 4 of weights, 8 SXTB16 and 8 SMLAD: the R rows are interleaved in
// groups of four columns, each row's four bytes ordered w[c], w[c+2], w[c+1], w[c+3], so
// that SXTB16 and SXTB16-ROR#8 yield the pairs (w[c], w[c+1]) and (w[c+2], w[c+3]) that
// line up with the activation words (x[c], x[c+1]) and (x[c+2], x[c+3]).
// The column count is a multiple of 4; sums never overflow (model_dims.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__ARM_FEATURE_DSP)
#include <arm_acle.h>
#endif

namespace turner::nn::fixed {

// Where weight (row r of R, column c) lives in a block of R interleaved rows.
constexpr std::size_t interleaved_offset(std::size_t rows, std::size_t r, std::size_t c) {
  constexpr std::size_t kByteOfColumn[4] = {0, 2, 1, 3};
  return (c / 4) * 4 * rows + 4 * r + kByteOfColumn[c % 4];
}

// acc[r] = Σ_c w(r, c) · x[c] for the 4 rows of one block; and Σ_c w(c) · x[c] for one
// row. Inline, so that the gate loop keeps its pointers in registers across both calls.
#if defined(__ARM_FEATURE_DSP)

namespace detail {

// Weights are int8 data inside a byte blob and activations int16 arrays: memcpy reads a
// word without breaking aliasing rules and compiles to one load (LDRD for aligned pairs).
inline std::uint32_t load_word(const void* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Bytes 0 and 2, sign-extended to two halfwords.
inline std::int32_t even_bytes(std::uint32_t w) { return __sxtb16(static_cast<std::int32_t>(w)); }

// Bytes 1 and 3. The rotate is part of the SXTB16 encoding; GCC 12 emits a separate ROR for
// __sxtb16(__ror(w, 8)), one instruction per four MACs.
inline std::int32_t odd_bytes(std::uint32_t w) {
  std::int32_t r;
  asm("sxtb16 %0, %1, ror #8" : "=r"(r) : "r"(w));
  return r;
}

}  // namespace detail

inline void dot_rows4(const std::int8_t* weights, const std::int16_t* x, std::size_t columns, std::int32_t acc[4]) {
  const auto* w = static_cast<const std::int8_t*>(__builtin_assume_aligned(weights, 4));
  const auto* a = static_cast<const std::int16_t*>(__builtin_assume_aligned(x, 4));
  const std::int16_t* const end = a + columns;
  std::int32_t a0 = 0, a1 = 0, a2 = 0, a3 = 0;
  while (a != end) {
    const auto x01 = static_cast<std::int32_t>(detail::load_word(a));
    const auto x23 = static_cast<std::int32_t>(detail::load_word(a + 2));
    const std::uint32_t w0 = detail::load_word(w), w1 = detail::load_word(w + 4);
    const std::uint32_t w2 = detail::load_word(w + 8), w3 = detail::load_word(w + 12);
    a0 = __smlad(detail::odd_bytes(w0), x23, __smlad(detail::even_bytes(w0), x01, a0));
    a1 = __smlad(detail::odd_bytes(w1), x23, __smlad(detail::even_bytes(w1), x01, a1));
    a2 = __smlad(detail::odd_bytes(w2), x23, __smlad(detail::even_bytes(w2), x01, a2));
    a3 = __smlad(detail::odd_bytes(w3), x23, __smlad(detail::even_bytes(w3), x01, a3));
    a += 4;
    w += 16;
  }
  acc[0] = a0;
  acc[1] = a1;
  acc[2] = a2;
  acc[3] = a3;
}

inline std::int32_t dot_row(const std::int8_t* weights, const std::int16_t* x, std::size_t columns) {
  const auto* w = static_cast<const std::int8_t*>(__builtin_assume_aligned(weights, 4));
  const auto* a = static_cast<const std::int16_t*>(__builtin_assume_aligned(x, 4));
  const std::int16_t* const end = a + columns;
  std::int32_t acc = 0;
  while (a != end) {
    const std::uint32_t w0 = detail::load_word(w);
    acc = __smlad(detail::even_bytes(w0), static_cast<std::int32_t>(detail::load_word(a)), acc);
    acc = __smlad(detail::odd_bytes(w0), static_cast<std::int32_t>(detail::load_word(a + 2)), acc);
    a += 4;
    w += 4;
  }
  return acc;
}

#else

inline void dot_rows4(const std::int8_t* weights, const std::int16_t* x, std::size_t columns, std::int32_t acc[4]) {
  std::int32_t sums[4] = {0, 0, 0, 0};
  for (std::size_t c = 0; c < columns; c += 4) {
    const std::int8_t* block = weights + c * 4;
    for (std::size_t r = 0; r < 4; ++r) {
      const std::int8_t* w = block + 4 * r;
      sums[r] += w[0] * x[c] + w[2] * x[c + 1] + w[1] * x[c + 2] + w[3] * x[c + 3];
    }
  }
  for (std::size_t r = 0; r < 4; ++r) acc[r] = sums[r];
}

inline std::int32_t dot_row(const std::int8_t* weights, const std::int16_t* x, std::size_t columns) {
  std::int32_t sum = 0;
  for (std::size_t c = 0; c < columns; c += 4) {
    const std::int8_t* w = weights + c;
    sum += w[0] * x[c] + w[2] * x[c + 1] + w[1] * x[c + 2] + w[3] * x[c + 3];
  }
  return sum;
}

#endif

}  // namespace turner::nn::fixed

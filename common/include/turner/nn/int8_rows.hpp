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

namespace turner::nn::fixed {

// Where weight (row r of R, column c) lives in a block of R interleaved rows.
constexpr std::size_t interleaved_offset(std::size_t rows, std::size_t r, std::size_t c) {
  constexpr std::size_t kByteOfColumn[4] = {0, 2, 1, 3};
  return (c / 4) * 4 * rows + 4 * r + kByteOfColumn[c % 4];
}

// acc[r] = Σ_c w(r, c) · x[c] for the 4 rows of one block.
void dot_rows4(const std::int8_t* weights, const std::int16_t* x, std::size_t columns, std::int32_t acc[4]);

// Σ_c w(c) · x[c] for one row.
std::int32_t dot_row(const std::int8_t* weights, const std::int16_t* x, std::size_t columns);

}  // namespace turner::nn::fixed

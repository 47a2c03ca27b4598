// The model blob, format version 1: how a trained S2SM model travels from the host to a
// device and is used there in place (flash), without copying. All fields little-endian,
// every section 4-byte aligned.
//
//   header            104 B   magic "TRNM", version, total size, scheme, dimensions,
//                             input headroom, provenance (dataset hash, seed, epochs,
//                             validation loss, source), self-test step count and tolerance
//   normalisation     min-max of the 24 inputs and 42 outputs (Sec. V-A), f32
//   per LSTM layer    float32:  bias f32[4H], W f32[4H × cols]
//                     int8:     cell-state fraction bits u32, bias Q3.12 i32[4H],
//                               row multiplier and shift of the W_x part i32[4H], u8[4H],
//                               the same of the W_h part, W i8[4H × cols]
//   output layer      float32:  bias f32[42], W f32[42 × H]
//                     int8:     scale f32[42], bias f32[42], W i8[42 × H]
//   self-test         inputs f32[steps × 24], expected outputs f32[steps × 42]
//   CRC-32            over every byte before it
//
// Gate rows are stored unit by unit (i_j, f_j, g_j, o_j), so that one unit's four rows are
// adjacent: the step can be sliced by units and the cell update done per unit. Columns are
// [x | h_{t−1}]. int8 rows have one scale for their W_x part and one for their W_h part
// (inputs and recurrent weights differ in size, and one shared scale would cost the
// smaller part its resolution); a unit's int8 block is its four W_x rows, then its four W_h
// rows, each interleaved as int8_rows.hpp describes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "turner/nn/model_dims.hpp"

namespace turner::nn::blob {

inline constexpr std::uint32_t kMagic = 0x4D4E5254u;  // "TRNM" as little-endian bytes
inline constexpr std::uint32_t kFormatVersion = 1;
inline constexpr std::size_t kSourceChars = 32;
inline constexpr std::uint32_t kMaxTestSteps = 64;

enum class Scheme : std::uint32_t {
  float32 = 1,
  int8_rows = 2,  // int8 weights, one scale per gate row; int16 activations and cell state
};

// Header field offsets.
namespace header {
inline constexpr std::size_t kMagic = 0;
inline constexpr std::size_t kVersion = 4;
inline constexpr std::size_t kTotalBytes = 8;
inline constexpr std::size_t kScheme = 12;
inline constexpr std::size_t kLayers = 16;
inline constexpr std::size_t kUnits = 20;
inline constexpr std::size_t kInputs = 24;
inline constexpr std::size_t kOutputs = 28;
inline constexpr std::size_t kFedBackOutputs = 32;
inline constexpr std::size_t kInputHeadroomLog2 = 36;
inline constexpr std::size_t kDatasetHash = 40;
inline constexpr std::size_t kSeed = 48;
inline constexpr std::size_t kEpochs = 56;
inline constexpr std::size_t kValidationLoss = 60;
inline constexpr std::size_t kTestSteps = 64;
inline constexpr std::size_t kTestTolerance = 68;
inline constexpr std::size_t kSource = 72;
inline constexpr std::size_t kSize = kSource + kSourceChars;
}  // namespace header

struct LayerLayout {
  std::size_t cell_frac_bits = 0;  // int8 only
  std::size_t bias = 0;
  std::size_t multiplier_x = 0;  // int8 only
  std::size_t shift_x = 0;       // int8 only
  std::size_t multiplier_h = 0;  // int8 only
  std::size_t shift_h = 0;       // int8 only
  std::size_t weights = 0;
};

struct Layout {
  std::size_t input_min = 0;
  std::size_t input_max = 0;
  std::size_t output_min = 0;
  std::size_t output_max = 0;
  std::array<LayerLayout, kMaxLayers> layers{};
  std::size_t output_scale = 0;  // int8 only
  std::size_t output_bias = 0;
  std::size_t output_weights = 0;
  std::size_t test_inputs = 0;
  std::size_t test_outputs = 0;
  std::size_t crc = 0;
  std::size_t total = 0;
};

constexpr std::size_t align4(std::size_t n) { return (n + 3u) & ~std::size_t{3}; }

// Precondition: dims.within_capacity().
constexpr Layout layout(const ModelDims& dims, Scheme scheme, std::uint32_t test_steps) {
  Layout l{};
  std::size_t at = header::kSize;
  const auto take = [&at](std::size_t bytes) {
    const std::size_t start = at;
    at += align4(bytes);
    return start;
  };
  l.input_min = take(4 * kInputs);
  l.input_max = take(4 * kInputs);
  l.output_min = take(4 * kOutputs);
  l.output_max = take(4 * kOutputs);
  const bool int8 = scheme == Scheme::int8_rows;
  for (std::size_t k = 0; k < dims.layers; ++k) {
    LayerLayout& layer = l.layers[k];
    if (int8) layer.cell_frac_bits = take(4);
    layer.bias = take(4 * dims.gate_rows());
    if (int8) {
      layer.multiplier_x = take(4 * dims.gate_rows());
      layer.shift_x = take(dims.gate_rows());
      layer.multiplier_h = take(4 * dims.gate_rows());
      layer.shift_h = take(dims.gate_rows());
    }
    layer.weights = take((int8 ? 1 : 4) * dims.layer_weights(k));
  }
  if (int8) l.output_scale = take(4 * kOutputs);
  l.output_bias = take(4 * kOutputs);
  l.output_weights = take((int8 ? 1 : 4) * dims.output_weights());
  l.test_inputs = take(4 * kInputs * test_steps);
  l.test_outputs = take(4 * kOutputs * test_steps);
  l.crc = take(4);
  l.total = at;
  return l;
}

// Index of gate g ∈ {i, f, g, o} of unit j in the unit-by-unit row order.
constexpr std::size_t gate_row(std::size_t unit, std::size_t gate) { return kGates * unit + gate; }

}  // namespace turner::nn::blob

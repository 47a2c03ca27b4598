// A parsed model blob: views into the blob's bytes (nothing copied), checked so that the
// inference engines can run it without further checks. parse() refuses any blob whose
// magic, version, size, CRC, dimensions, scheme or values are wrong, naming the field.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "turner/expected.hpp"
#include "turner/nn/blob_error.hpp"
#include "turner/nn/model_blob_layout.hpp"
#include "turner/nn/model_dims.hpp"

namespace turner::nn {

// A little-endian array of T inside a blob, read element by element with memcpy: the blob
// is bytes, and the targets are little-endian (static_assert in model_blob.cpp).
template <typename T>
class PackedArray {
 public:
  PackedArray() = default;
  PackedArray(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  T operator[](std::size_t i) const {
    T v;
    std::memcpy(&v, data_ + i * sizeof(T), sizeof(T));
    return v;
  }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] const std::uint8_t* data() const { return data_; }

 private:
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
};

struct Provenance {
  std::uint64_t dataset_hash = 0;
  std::uint64_t seed = 0;
  std::uint32_t epochs = 0;
  float validation_loss = 0.0f;
  std::array<char, blob::kSourceChars + 1> source{};  // NUL-terminated
};

struct Normalisation {
  PackedArray<float> input_min, input_max;    // 24 each
  PackedArray<float> output_min, output_max;  // 42 each
};

struct LayerView {
  PackedArray<float> bias;                 // float32: 4H
  PackedArray<float> weights;              // float32: 4H × cols, rows unit by unit
  std::uint32_t cell_frac_bits = 0;        // int8: F of the Q(15−F).F cell state
  PackedArray<std::int32_t> bias_q12;      // int8
  PackedArray<std::int32_t> multiplier_x;  // int8: the W_x part of each row
  PackedArray<std::uint8_t> shift_x;
  PackedArray<std::int32_t> multiplier_h;  // int8: the W_h part
  PackedArray<std::uint8_t> shift_h;
  const std::int8_t* weights_q = nullptr;  // int8, per unit W_x then W_h rows, interleaved
};

struct OutputView {
  PackedArray<float> bias;                 // 42
  PackedArray<float> weights;              // float32: 42 × H
  PackedArray<float> scale;                // int8: accumulator → normalised output
  const std::int8_t* weights_q = nullptr;  // int8: 42 rows of H, interleaved
};

struct TestVector {
  std::uint32_t steps = 0;
  float tolerance = 0.0f;      // max |error| in normalised output units
  PackedArray<float> inputs;   // steps × 24, physical units
  PackedArray<float> outputs;  // steps × 42, physical units
};

struct ModelView {
  ModelDims dims;
  blob::Scheme scheme = blob::Scheme::float32;
  // int8: layer-0 inputs are stored as x / 2^headroom so that inputs up to 2^headroom times
  // the training range still fit Q15.
  std::uint32_t input_headroom_log2 = 0;
  Provenance provenance;
  Normalisation normalisation;
  std::array<LayerView, kMaxLayers> layers{};
  OutputView output;
  TestVector test;
  std::uint32_t total_bytes = 0;
  std::uint32_t crc = 0;
};

// The blob must stay alive and unchanged while the view is used.
Expected<ModelView, blob::Error> parse_model_blob(std::span<const std::uint8_t> bytes);

}  // namespace turner::nn

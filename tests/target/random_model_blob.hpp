// Model blobs made on the device itself from a seed, for on-target checks and benchmarks:
// megabytes of weights are generated into static storage instead of being linked in, and
// the host build of the same program makes the same bytes. The weights are untrained but
// scaled like a freshly initialised network (±1/√H), so the gates work in their normal
// range and every part of the arithmetic is exercised.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>

#include "turner/codec/crc32.hpp"
#include "turner/nn/model_blob_layout.hpp"
#include "xorshift.hpp"

namespace turner::testing {

constexpr std::size_t model_blob_bytes(const nn::ModelDims& d, nn::blob::Scheme s) {
  return nn::blob::layout(d, s, 0).total;
}

// ⌈log2 n⌉ for the row multipliers' shifts.
constexpr int ceil_log2(std::uint32_t n) {
  int k = 0;
  while ((1u << k) < n) ++k;
  return k;
}

class BlobFiller {
 public:
  explicit BlobFiller(std::span<std::uint8_t> out) : out_(out) {}
  template <typename T>
  void put(std::size_t offset, std::size_t index, T value) {
    std::memcpy(out_.data() + offset + index * sizeof(T), &value, sizeof(T));
  }

 private:
  std::span<std::uint8_t> out_;
};

// Writes a model of dims and scheme into out (at least model_blob_bytes long, 4-byte
// aligned), with no self-test steps; returns the blob's bytes.
inline std::span<const std::uint8_t> make_random_model_blob(std::span<std::uint8_t> out, const nn::ModelDims& d,
                                                            nn::blob::Scheme scheme, std::uint32_t seed) {
  namespace h = nn::blob::header;
  const nn::blob::Layout at = nn::blob::layout(d, scheme, 0);
  const bool int8 = scheme == nn::blob::Scheme::int8_rows;
  std::memset(out.data(), 0, at.total);
  BlobFiller b(out);
  b.put<std::uint32_t>(h::kMagic, 0, nn::blob::kMagic);
  b.put<std::uint32_t>(h::kVersion, 0, nn::blob::kFormatVersion);
  b.put<std::uint32_t>(h::kTotalBytes, 0, static_cast<std::uint32_t>(at.total));
  b.put<std::uint32_t>(h::kScheme, 0, static_cast<std::uint32_t>(scheme));
  b.put<std::uint32_t>(h::kLayers, 0, d.layers);
  b.put<std::uint32_t>(h::kUnits, 0, d.units);
  b.put<std::uint32_t>(h::kInputs, 0, nn::kInputs);
  b.put<std::uint32_t>(h::kOutputs, 0, nn::kOutputs);
  b.put<std::uint32_t>(h::kFedBackOutputs, 0, nn::kFedBackOutputs);
  b.put<std::uint32_t>(h::kInputHeadroomLog2, 0, int8 ? 1u : 0u);
  for (std::size_t i = 0; i < nn::kInputs; ++i) {
    b.put(at.input_min, i, -1.0f);
    b.put(at.input_max, i, 1.0f);
  }
  for (std::size_t i = 0; i < nn::kOutputs; ++i) {
    b.put(at.output_min, i, -2.0f);
    b.put(at.output_max, i, 2.0f);
  }
  Xorshift32 rng(seed);
  // Real weights uniform in ±1/√H: int8 codes over the full range with a row scale of
  // (1/√H)/127, i.e. a Q3.12 multiplier of about 2^−(13 + log2 √H).
  const int shift = 40 + (ceil_log2(d.units) + 1) / 2;
  const float weight_range = 1.0f / static_cast<float>(1 << ((ceil_log2(d.units) + 1) / 2));
  for (std::size_t l = 0; l < d.layers; ++l) {
    const nn::blob::LayerLayout& layer = at.layers[l];
    if (int8) {
      b.put<std::uint32_t>(layer.cell_frac_bits, 0, 12);
      for (std::size_t r = 0; r < d.gate_rows(); ++r) {
        b.put<std::int32_t>(layer.bias, r, static_cast<std::int32_t>(rng.next() % 8193) - 4096);
        b.put<std::int32_t>(layer.multiplier_x, r, static_cast<std::int32_t>((1u << 30) | (rng.next() >> 2)));
        b.put<std::uint8_t>(layer.shift_x, r, static_cast<std::uint8_t>(shift));
        b.put<std::int32_t>(layer.multiplier_h, r, static_cast<std::int32_t>((1u << 30) | (rng.next() >> 2)));
        b.put<std::uint8_t>(layer.shift_h, r, static_cast<std::uint8_t>(shift));
      }
      for (std::size_t w = 0; w < d.layer_weights(l); ++w) {
        b.put<std::int8_t>(layer.weights, w, static_cast<std::int8_t>(static_cast<int>(rng.next() % 255) - 127));
      }
    } else {
      for (std::size_t r = 0; r < d.gate_rows(); ++r) b.put(layer.bias, r, rng.uniform(-1.0f, 1.0f));
      for (std::size_t w = 0; w < d.layer_weights(l); ++w)
        b.put(layer.weights, w, rng.uniform(-weight_range, weight_range));
    }
  }
  for (std::size_t k = 0; k < nn::kOutputs; ++k) {
    b.put(at.output_bias, k, rng.uniform(-0.1f, 0.1f));
    if (int8) b.put(at.output_scale, k, weight_range / (127.0f * 32768.0f));
  }
  for (std::size_t w = 0; w < d.output_weights(); ++w) {
    if (int8) {
      b.put<std::int8_t>(at.output_weights, w, static_cast<std::int8_t>(static_cast<int>(rng.next() % 255) - 127));
    } else {
      b.put(at.output_weights, w, rng.uniform(-weight_range, weight_range));
    }
  }
  const std::span<const std::uint8_t> body(out.data(), at.crc);
  b.put<std::uint32_t>(at.crc, 0, codec::crc32(body));
  return {out.data(), at.total};
}

}  // namespace turner::testing

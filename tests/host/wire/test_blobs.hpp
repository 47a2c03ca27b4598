// Model blobs for the device tests: small initialised (untrained) S2SM networks whose
// normalisation ranges keep every predicted leader response close to the test arms' start
// pose (device_rig.hpp) and slow, so that an autonomous run is stopped only by what a test
// provokes.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "../nn/random_model.hpp"
#include "turner/codec/crc32.hpp"
#include "turner/nn/model_blob_layout.hpp"

namespace turner::testing {

inline nn_host::MinMax device_ranges() {
  // Around the test arms' start pose.
  return nn_host::test_models::ranges_around(
      {{0.0f, 0.3f, -1.2f, 0.0f, 0.4f, 0.0f, 0.3f}, 0.05f, 0.2f, 0.5f, {-0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 20.0f}});
}

inline std::vector<nn_host::Sequence> device_walks(std::uint32_t seed) {
  const nn_host::MinMax m = device_ranges();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  nn_host::Sequence s;
  s.episode_id = "walk";
  for (std::size_t k = 0; k < 40; ++k) {
    for (std::size_t i = 0; i < nn::kInputs; ++i)
      s.inputs.push_back(m.input_min[i] + u(rng) * (m.input_max[i] - m.input_min[i]));
    s.targets.insert(s.targets.end(), nn::kOutputs, 0.0f);
  }
  return {s};
}

inline std::vector<std::uint8_t> int8_model(std::size_t layers, std::size_t units, std::uint64_t seed) {
  const nn_host::Parameters<float> p = nn_host::test_models::parameters(layers, units, seed);
  const std::vector<nn_host::Sequence> walks = device_walks(static_cast<std::uint32_t>(seed));
  const nn_host::Calibration c = nn_host::calibrate(p, nn_host::normalise(walks, device_ranges()));
  return nn_host::export_int8_blob(p, device_ranges(), {seed, seed, 1, 0.01f, "device-test"},
                                   nn_host::choose_formats(c), c, nn_host::test_models::first_inputs(walks.front(), 4));
}

inline std::vector<std::uint8_t> float_model(std::size_t layers, std::size_t units, std::uint64_t seed) {
  const nn_host::Parameters<float> p = nn_host::test_models::parameters(layers, units, seed);
  const std::vector<nn_host::Sequence> walks = device_walks(static_cast<std::uint32_t>(seed));
  return nn_host::export_float_blob(p, device_ranges(), {seed, seed, 1, 0.01f, "device-test"},
                                    nn_host::test_models::first_inputs(walks.front(), 4));
}

// The same blob with its expected self-test outputs moved, and the CRC made right again:
// well-formed, but it no longer computes what it claims.
inline std::vector<std::uint8_t> with_wrong_self_test(std::vector<std::uint8_t> blob, std::size_t layers,
                                                      std::size_t units) {
  const nn::blob::Layout at =
      nn::blob::layout(nn::ModelDims{static_cast<std::uint32_t>(layers), static_cast<std::uint32_t>(units)},
                       nn::blob::Scheme::int8_rows, 4);
  float first;
  std::memcpy(&first, blob.data() + at.test_outputs, sizeof first);
  first += 1.0f;
  std::memcpy(blob.data() + at.test_outputs, &first, sizeof first);
  const std::uint32_t crc = codec::crc32(std::span<const std::uint8_t>(blob.data(), at.crc));
  std::memcpy(blob.data() + at.crc, &crc, sizeof crc);
  return blob;
}

}  // namespace turner::testing

// Trained parameters to a float32 model blob and back: the trainer's gate-blocked rows
// [i; f; g; o] become the blob's unit-by-unit rows, [W_x | W_h] one row each.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "turner/nn/model_blob.hpp"
#include "turner/nn_host/blob_writer.hpp"
#include "turner/nn_host/parameters.hpp"

namespace turner::nn_host {

// Self-test tolerance of float blobs: the float path gives the same bits on every target;
// the margin only covers a device compiled with other floating-point contraction settings.
inline constexpr float kFloatSelfTestTolerance = 1e-5f;

std::vector<std::uint8_t> export_float_blob(const Parameters<float>& p, const MinMax& normalisation,
                                            const BlobProvenance& provenance,
                                            const std::vector<std::array<float, nn::kInputs>>& test_inputs);

// Precondition: a float32 view.
Parameters<float> import_float_parameters(const nn::ModelView& view);
MinMax import_normalisation(const nn::ModelView& view);

}  // namespace turner::nn_host

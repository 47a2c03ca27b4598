// From a float model to the int8_rows scheme (fixed_point.hpp), calibrated on the training
// data as the device will see it: the recorded follower response as input (teacher
// forcing), because on the robot the model is fed the measured follower, not itself.
//   layer-0 inputs   Q15 of x / 2^k, k the smallest ≥ 1 with |x| < 2^k on the training data
//                    (at least a 2× margin beyond the training range before saturating)
//   cell state       F = 15 − (integer bits for 1.25 × the largest |c| seen)
//   gate rows        one scale per row of [W_x | W_h]: max |w| / 127, symmetric int8
//   output rows      the same, dequantised to float by the row scale
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "turner/nn_host/batch.hpp"
#include "turner/nn_host/blob_writer.hpp"
#include "turner/nn_host/parameters.hpp"

namespace turner::nn_host {

struct Calibration {
  float max_abs_input = 0.0f;       // normalised layer-0 inputs
  std::vector<float> max_abs_cell;  // per layer
};

Calibration calibrate(const Parameters<float>& p, const std::vector<SequenceData>& training);

struct FixedFormats {
  std::uint32_t input_headroom_log2 = 1;
  std::vector<std::uint32_t> cell_frac_bits;  // per layer
};

FixedFormats choose_formats(const Calibration& calibration);

// Throws std::invalid_argument if a row's weights are too large for the format (|w| ≥ 1016).
std::vector<std::uint8_t> export_int8_blob(const Parameters<float>& p, const MinMax& normalisation,
                                           const BlobProvenance& provenance, const FixedFormats& formats,
                                           const std::vector<std::array<float, nn::kInputs>>& test_inputs);

}  // namespace turner::nn_host

// From a float model to the int8_rows scheme (fixed_point.hpp), calibrated on the training
// data as the device will see it: the recorded follower response as input (teacher
// forcing), because on the robot the model is fed the measured follower, not itself.
//   layer-0 inputs   Q15 of x / 2^k, k the smallest with 2·|x| < 2^k on the training data
//                    (at least a 4× margin beyond the training range before saturating:
//                    validation inputs reach 2.2 × the training range, and saturating them
//                    at 2× cost 4.9e-2 of output on their own)
//   cell state       F = 15 − (integer bits for 1.25 × the largest |c| seen)
//   gate rows        one scale for each row's W_x part and one for its W_h part:
//                    max |w| / 127, symmetric int8, rounded row by row with compensation
//                    over the row's columns [x | h_{t−1}] (compensated_rounding.hpp); the
//                    bias absorbs the mean error that leaves on the calibration data
//                    (Σ (w − ŵ) · mean input)
//   output rows      one scale per row, rounded with compensation over h, dequantised to float
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "turner/nn/model_blob.hpp"
#include "turner/nn_host/batch.hpp"
#include "turner/nn_host/blob_writer.hpp"
#include "turner/nn_host/parameters.hpp"
#include "turner/nn_host/training_data.hpp"

namespace turner::nn_host {

struct Calibration {
  float max_abs_input = 0.0f;                   // normalised layer-0 inputs
  std::vector<float> max_abs_cell;              // per layer
  std::vector<Eigen::VectorXd> mean_columns;    // per layer: mean of [x | h_{t−1}] over all steps
  std::vector<Eigen::MatrixXd> second_moments;  // per layer: E[v vᵀ], v = [x | h_{t−1}]
  Eigen::MatrixXd top_second_moment;            // E[h hᵀ] of the last layer's h_t (the output layer's input)
};

// Damping of the compensated rounding (a fraction of the second moment's mean diagonal).
// On the 2 × 128 SIL model (runs/b25), fixed vs float over the 24 validation episodes: RMS
// 4.9e-4 to 5.3e-4 for any damping from 1e-4 to 3e-2 (plain rounding: 1.9e-3); the max,
// which one output with the largest output weights (leader θ̇8) sets, varies with it by
// chance: 6.9e-3 to 1.8e-2, 8.7e-3 at this value (plain rounding: 3.3e-2).
inline constexpr double kRoundingDamping = 3e-3;

Calibration calibrate(const Parameters<float>& p, const std::vector<SequenceData>& training);

struct FixedFormats {
  std::uint32_t input_headroom_log2 = 1;
  std::vector<std::uint32_t> cell_frac_bits;  // per layer
  double rounding_damping = kRoundingDamping;
};

FixedFormats choose_formats(const Calibration& calibration);

// Throws std::invalid_argument if weights or biases are too large for the format (a row's
// largest weight 254 or more, a bias beyond ±4096): signs of a diverged model.
std::vector<std::uint8_t> export_int8_blob(const Parameters<float>& p, const MinMax& normalisation,
                                           const BlobProvenance& provenance, const FixedFormats& formats,
                                           const Calibration& calibration,
                                           const std::vector<std::array<float, nn::kInputs>>& test_inputs);

struct Quantised {
  std::vector<std::uint8_t> blob;
  Calibration calibration;
  FixedFormats formats;
};

// The whole step from a float blob (`turner train`) to the device's int8 blob, calibrated on
// data the model was trained on. Throws std::invalid_argument for a blob that is not float
// or was trained on other data (its dataset hash).
Quantised quantise(const nn::ModelView& float_model, const std::string& model_name, const TrainingData& data);

}  // namespace turner::nn_host

// The min-max normalisation of Sec. V-A, fitted on the training sequences: each of the 24
// inputs and 42 outputs is mapped to [−1, 1] over its training range. The follower's
// response appears both as input and as the first 21 outputs; both get the range of all
// its values, so that a fed-back prediction is already a normalised input.
#pragma once

#include <array>
#include <vector>

#include "turner/nn/model_dims.hpp"
#include "turner/nn_host/sequence.hpp"

namespace turner::nn_host {

struct MinMax {
  std::array<float, nn::kInputs> input_min{}, input_max{};
  std::array<float, nn::kOutputs> output_min{}, output_max{};
};

// A value that never changes in training (a joint the operator never moved) gets a range of
// ±1 around it instead of an empty one, so that it normalises to 0 rather than dividing by 0.
MinMax fit_min_max(const std::vector<Sequence>& training);

}  // namespace turner::nn_host

// A training sequence of the S2SM model: at 50 Hz, step k's 24 inputs (follower response and
// commands at k) and 42 targets (follower and leader responses at k + 1), in physical units.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "turner/nn/model_dims.hpp"

namespace turner::nn_host {

struct Sequence {
  std::string episode_id;
  std::size_t phase = 0;       // which of the down-sampling offsets (0…9 for 500 → 50 Hz)
  std::vector<float> inputs;   // steps × kInputs, step-major
  std::vector<float> targets;  // steps × kOutputs

  [[nodiscard]] std::size_t steps() const { return inputs.size() / nn::kInputs; }
  [[nodiscard]] std::span<const float, nn::kInputs> input(std::size_t k) const {
    return std::span<const float, nn::kInputs>(inputs.data() + k * nn::kInputs, nn::kInputs);
  }
  [[nodiscard]] std::span<const float, nn::kOutputs> target(std::size_t k) const {
    return std::span<const float, nn::kOutputs>(targets.data() + k * nn::kOutputs, nn::kOutputs);
  }
};

}  // namespace turner::nn_host

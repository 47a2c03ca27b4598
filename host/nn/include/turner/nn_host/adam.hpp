// Adam (Kingma & Ba; the paper's optimiser, Sec. V-A) over a flat parameter array, with
// bias-corrected first and second moments.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace turner::nn_host {

struct AdamState {
  std::vector<float> m;
  std::vector<float> v;
  std::uint64_t steps = 0;
};

struct AdamConfig {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

void adam_step(const AdamConfig& config, AdamState& state, std::span<float> parameters,
               std::span<const float> gradient);

}  // namespace turner::nn_host

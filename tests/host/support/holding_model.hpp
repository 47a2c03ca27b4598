// Untrained S2SM networks that hold the SIL follower near a pose: their normalisation ranges
// lie within ±spread of it, so every prediction stays about there. For the autonomous-trial
// tests, which need a model that runs the whole trial without provoking anything.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "../nn/random_model.hpp"
#include "turner/nn_host/float_export.hpp"
#include "turner/nn_host/quantiser.hpp"

namespace turner::testing {

// θ1, θ2, θ4…θ8 of the SIL arms' resting pose.
inline constexpr std::array<float, 7> kSilHome = {0.0f, 0.594f, -2.507f, 0.0f, -1.244f, 0.0f, 0.301f};

inline nn_host::MinMax ranges_around(const std::array<float, 7>& theta, float spread) {
  return nn_host::test_models::ranges_around({theta, spread, 0.2f, 1.0f, {0.4f, -0.1f, 3.0f}, {0.6f, 0.1f, 13.0f}});
}

// A 2 × 16 int8 model over those ranges, calibrated on their midpoints.
inline std::vector<std::uint8_t> holding_int8_model(const nn_host::MinMax& m, std::uint64_t seed,
                                                    const std::string& label) {
  const nn_host::Parameters<float> p = nn_host::test_models::parameters(2, 16, seed);
  nn_host::Sequence s;
  s.episode_id = "hold";
  for (std::size_t k = 0; k < 20; ++k) {
    for (std::size_t i = 0; i < nn::kInputs; ++i) s.inputs.push_back(0.5f * (m.input_min[i] + m.input_max[i]));
    s.targets.insert(s.targets.end(), nn::kOutputs, 0.0f);
  }
  const nn_host::Calibration c = nn_host::calibrate(p, nn_host::normalise({s}, m));
  return nn_host::export_int8_blob(p, m, {seed, seed, 1, 0.01f, label}, nn_host::choose_formats(c), c,
                                   nn_host::test_models::first_inputs(s, 4));
}

}  // namespace turner::testing

// The blob's embedded test vector re-run on a device after loading (the self-test that
// confirms a newly written model, as MCUboot confirms an image): a few steps from a reset
// state, each output compared with the exporter's in normalised units.
#pragma once

#include <array>
#include <cstdint>

#include "turner/math/scalar.hpp"
#include "turner/nn/lstm_engine.hpp"
#include "turner/nn/model_blob.hpp"

namespace turner::nn {

struct SelfTestResult {
  bool passed = false;
  float max_error = 0.0f;  // normalised output units
  std::uint32_t steps = 0;
};

// Leaves the engine reset.
template <LstmEngine E>
SelfTestResult run_self_test(E& engine, const ModelView& model) {
  SelfTestResult result{true, 0.0f, model.test.steps};
  engine.reset();
  for (std::size_t t = 0; t < model.test.steps; ++t) {
    std::array<float, kInputs> input;
    for (std::size_t i = 0; i < kInputs; ++i) input[i] = model.test.inputs[t * kInputs + i];
    const std::span<const float, kOutputs> out = run_step(engine, input);
    for (std::size_t k = 0; k < kOutputs; ++k) {
      const float half_range = 0.5f * (model.normalisation.output_max[k] - model.normalisation.output_min[k]);
      const float error = math::abs(out[k] - model.test.outputs[t * kOutputs + k]) / half_range;
      if (!(error <= model.test.tolerance)) result.passed = false;
      if (!(error <= result.max_error)) result.max_error = error;
    }
  }
  engine.reset();
  return result;
}

}  // namespace turner::nn

#include "turner/nn/float_lstm.hpp"

#include <algorithm>

#include "turner/math/scalar.hpp"
#include "turner/nn/normalisation.hpp"

namespace turner::nn {

// math::exp is accurate for |x| ≤ 80; beyond ±40 both functions are at their limits in float.
float sigmoid(float x) { return 1.0f / (1.0f + math::exp(-math::clamp(x, -40.0f, 40.0f))); }
float tanh(float x) { return 1.0f - 2.0f / (math::exp(2.0f * math::clamp(x, -20.0f, 20.0f)) + 1.0f); }

std::optional<BindError> FloatLstmCore::bind(const ModelView& model) {
  if (model.scheme != blob::Scheme::float32) return BindError::wrong_scheme;
  if (lstm_state_values(model.dims.layers, model.dims.units) > storage_.size()) return BindError::beyond_capacity;
  model_ = model;
  state_ = StateLayout<float>::carve(storage_, model_.dims);
  reset();
  return std::nullopt;
}

void FloatLstmCore::reset() {
  std::fill(storage_.begin(), storage_.end(), 0.0f);
  output_.fill(0.0f);
  output_normalised_.fill(0.0f);
}

void FloatLstmCore::load_input(std::span<const float, kInputs> input) {
  const Normalisation& n = model_.normalisation;
  for (std::size_t i = 0; i < kInputs; ++i) state_.xh[0][i] = normalise(input[i], n.input_min[i], n.input_max[i]);
}

void FloatLstmCore::run_units(std::size_t layer, std::size_t first, std::size_t end) {
  const LayerView& w = model_.layers[layer];
  const std::size_t columns = model_.dims.layer_columns(layer);
  const float* const xh = state_.xh[layer];
  float* const c = state_.c[layer];
  float* const h = state_.new_h(layer, model_.dims.layers);
  for (std::size_t j = first; j < end; ++j) {
    float z[kGates];
    for (std::size_t g = 0; g < kGates; ++g) {
      const std::size_t row = blob::gate_row(j, g);
      const std::size_t base = row * columns;
      float sum = w.bias[row];
      for (std::size_t k = 0; k < columns; ++k) sum += w.weights[base + k] * xh[k];
      z[g] = sum;
    }
    const float c_new = sigmoid(z[1]) * c[j] + sigmoid(z[0]) * tanh(z[2]);
    c[j] = c_new;
    h[j] = sigmoid(z[3]) * tanh(c_new);
  }
}

void FloatLstmCore::finish_layer(std::size_t layer) {
  const float* const h = state_.new_h(layer, model_.dims.layers);
  std::copy(h, h + model_.dims.units, state_.xh[layer] + model_.dims.layer_inputs(layer));
}

void FloatLstmCore::run_output() {
  const OutputView& w = model_.output;
  const Normalisation& n = model_.normalisation;
  const std::size_t units = model_.dims.units;
  for (std::size_t k = 0; k < kOutputs; ++k) {
    float y = w.bias[k];
    for (std::size_t j = 0; j < units; ++j) y += w.weights[k * units + j] * state_.top[j];
    output_normalised_[k] = y;
    output_[k] = denormalise(y, n.output_min[k], n.output_max[k]);
  }
}

std::span<const float> FloatLstmCore::hidden(std::size_t layer) const {
  return {state_.xh[layer] + model_.dims.layer_inputs(layer), model_.dims.units};
}

std::span<const float> FloatLstmCore::cell(std::size_t layer) const { return {state_.c[layer], model_.dims.units}; }

}  // namespace turner::nn

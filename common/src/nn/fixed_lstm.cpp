#include "turner/nn/fixed_lstm.hpp"

#include <algorithm>

#include "turner/nn/activation_tables.hpp"
#include "turner/nn/fixed_point.hpp"
#include "turner/nn/int8_rows.hpp"
#include "turner/nn/normalisation.hpp"

namespace turner::nn {

using namespace fixed;

std::optional<BindError> FixedLstmCore::bind(const ModelView& model) {
  if (model.scheme != blob::Scheme::int8_rows) return BindError::wrong_scheme;
  if (lstm_state_values(model.dims.layers, model.dims.units) > storage_.size()) return BindError::beyond_capacity;
  model_ = model;
  state_ = StateLayout<std::int16_t>::carve(storage_, model_.dims);
  reset();
  return std::nullopt;
}

void FixedLstmCore::reset() {
  std::fill(storage_.begin(), storage_.end(), std::int16_t{0});
  output_.fill(0.0f);
  output_normalised_.fill(0.0f);
}

void FixedLstmCore::load_input(std::span<const float, kInputs> input) {
  const Normalisation& n = model_.normalisation;
  // Q15 of x / 2^headroom.
  const float scale = static_cast<float>(1 << (kActivationFracBits - static_cast<int>(model_.input_headroom_log2)));
  std::int16_t* const x = state_.xh[0];
  for (std::size_t i = 0; i < kInputs; ++i) {
    const float v = normalise(input[i], n.input_min[i], n.input_max[i]) * scale;
    const float clamped = v > 32767.0f ? 32767.0f : (v < -32768.0f ? -32768.0f : v);
    x[i] = static_cast<std::int16_t>(clamped >= 0.0f ? clamped + 0.5f : clamped - 0.5f);
  }
}

void FixedLstmCore::run_units(std::size_t layer, std::size_t first, std::size_t end) {
  const LayerView& w = model_.layers[layer];
  const std::size_t inputs = model_.dims.layer_inputs(layer);
  const std::size_t units = model_.dims.units;
  const std::int16_t* const xh = state_.xh[layer];
  std::int16_t* const c = state_.c[layer];
  std::int16_t* const h = state_.new_h(layer, model_.dims.layers);
  const int cell_frac = static_cast<int>(w.cell_frac_bits);
  for (std::size_t j = first; j < end; ++j) {
    const std::int8_t* const block = w.weights_q + j * kGates * (inputs + units);
    std::int32_t acc_x[kGates], acc_h[kGates];
    dot_rows4(block, xh, inputs, acc_x);
    dot_rows4(block + kGates * inputs, xh + inputs, units, acc_h);
    std::int16_t z[kGates];
    for (std::size_t g = 0; g < kGates; ++g) {
      const std::size_t row = blob::gate_row(j, g);
      z[g] = saturate16(requantize(acc_x[g], w.multiplier_x[row], w.shift_x[row]) +
                        requantize(acc_h[g], w.multiplier_h[row], w.shift_h[row]) + w.bias_q12[row]);
    }
    const std::int32_t i = sigmoid_q15(z[0]);
    const std::int32_t f = sigmoid_q15(z[1]);
    const std::int32_t g = tanh_q15(z[2]);
    const std::int16_t o = sigmoid_q15(z[3]);
    // c_t = f ⊙ c_{t−1} + i ⊙ g: Q15 × Q.F → Q.F, Q15 × Q15 → Q.F.
    const std::int32_t kept = rounding_shift32(f * c[j], kActivationFracBits);
    const std::int32_t added = rounding_shift32(i * g, 2 * kActivationFracBits - cell_frac);
    const std::int16_t c_new = saturate16(kept + added);
    c[j] = c_new;
    // h_t = o ⊙ tanh(c_t)
    h[j] = multiply_q15(o, tanh_q15(rescale(c_new, cell_frac, kGateFracBits)));
  }
}

void FixedLstmCore::finish_layer(std::size_t layer) {
  const std::size_t units = model_.dims.units;
  const std::int16_t* const h = state_.new_h(layer, model_.dims.layers);
  std::copy(h, h + units, state_.xh[layer] + model_.dims.layer_inputs(layer));
}

void FixedLstmCore::run_output() {
  const OutputView& w = model_.output;
  const Normalisation& n = model_.normalisation;
  const std::size_t units = model_.dims.units;
  for (std::size_t k = 0; k < kOutputs; ++k) {
    const std::int32_t acc = dot_row(w.weights_q + k * units, state_.top, units);
    const float y = static_cast<float>(acc) * w.scale[k] + w.bias[k];
    output_normalised_[k] = y;
    output_[k] = denormalise(y, n.output_min[k], n.output_max[k]);
  }
}

std::span<const std::int16_t> FixedLstmCore::hidden(std::size_t layer) const {
  return {state_.xh[layer] + model_.dims.layer_inputs(layer), model_.dims.units};
}

std::span<const std::int16_t> FixedLstmCore::cell(std::size_t layer) const {
  return {state_.c[layer], model_.dims.units};
}

}  // namespace turner::nn

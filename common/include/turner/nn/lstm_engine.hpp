// What every inference path of the S2SM model offers (float32 and fixed point): one step
// taken in pieces, so that the slice scheduler can spread it over control ticks.
//   load_input      the 24 inputs in physical units, normalised and stored
//   run_units       units [first, end) of one layer: gates, cell and hidden update
//   finish_layer    the layer's new h becomes its h_{t−1} for the next step
//   run_output      the fully connected layer, outputs in physical units
// Layers must run in order, each fully, then the output; reset() zeroes h and c.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

#include "turner/nn/model_dims.hpp"

namespace turner::nn {

template <typename E>
concept LstmEngine = requires(E engine, const E& view, std::span<const float, kInputs> input, std::size_t n) {
  { view.dims() } -> std::same_as<const ModelDims&>;
  engine.reset();
  engine.load_input(input);
  engine.run_units(n, n, n);
  engine.finish_layer(n);
  engine.run_output();
  { view.output() } -> std::same_as<std::span<const float, kOutputs>>;
  { view.output_normalised() } -> std::same_as<std::span<const float, kOutputs>>;
};

// Why an engine cannot take a model.
enum class BindError : std::uint8_t {
  wrong_scheme,     // a float32 blob given to the fixed-point engine or the reverse
  beyond_capacity,  // more layers or units than this engine's storage holds
};

const char* describe(BindError e);

// One whole step: every layer, then the output.
template <LstmEngine E>
std::span<const float, kOutputs> run_step(E& engine, std::span<const float, kInputs> input) {
  engine.load_input(input);
  const ModelDims& d = engine.dims();
  for (std::size_t l = 0; l < d.layers; ++l) {
    engine.run_units(l, 0, d.units);
    engine.finish_layer(l);
  }
  engine.run_output();
  return engine.output();
}

}  // namespace turner::nn

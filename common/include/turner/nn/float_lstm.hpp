// The float32 S2SM inference path: the reference the fixed-point path is measured against
// and the path for models too small to need quantisation. σ and tanh come from math::exp,
// so the host and the Cortex-M builds give the same bits.
//
// Memory: the state (lstm_state.hpp) in float, inside the object; weights are read in
// place from the blob. No call allocates.
#pragma once

#include <array>
#include <optional>
#include <span>

#include "turner/nn/lstm_engine.hpp"
#include "turner/nn/lstm_state.hpp"
#include "turner/nn/model_blob.hpp"

namespace turner::nn {

class FloatLstmCore {
 public:
  FloatLstmCore(const FloatLstmCore&) = delete;
  FloatLstmCore& operator=(const FloatLstmCore&) = delete;

  // Takes a float32 model that fits the storage and resets the state.
  std::optional<BindError> bind(const ModelView& model);

  [[nodiscard]] const ModelDims& dims() const { return model_.dims; }
  void reset();
  void load_input(std::span<const float, kInputs> input);
  void run_units(std::size_t layer, std::size_t first, std::size_t end);
  void finish_layer(std::size_t layer);
  void run_output();
  [[nodiscard]] std::span<const float, kOutputs> output() const { return output_; }
  [[nodiscard]] std::span<const float, kOutputs> output_normalised() const { return output_normalised_; }

  [[nodiscard]] std::span<const float> hidden(std::size_t layer) const;
  [[nodiscard]] std::span<const float> cell(std::size_t layer) const;

 protected:
  explicit FloatLstmCore(std::span<float> storage) : storage_(storage) {}
  ~FloatLstmCore() = default;

 private:
  std::span<float> storage_;
  ModelView model_{};
  StateLayout<float> state_{};
  std::array<float, kOutputs> output_{};
  std::array<float, kOutputs> output_normalised_{};
};

template <std::size_t MaxLayers, std::size_t MaxUnits>
class FloatLstm : private StateStorage<float, lstm_state_values(MaxLayers, MaxUnits)>, public FloatLstmCore {
 public:
  static constexpr std::size_t kStateBytes = lstm_state_values(MaxLayers, MaxUnits) * sizeof(float);
  FloatLstm() : FloatLstmCore(this->values) {}
};

// σ and tanh of the float path (and of the trainer's reference checks).
float sigmoid(float x);
float tanh(float x);

}  // namespace turner::nn

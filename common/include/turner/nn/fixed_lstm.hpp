// The fixed-point S2SM inference path: int8 weights with one scale per gate row, int16
// activations and cell state, σ and tanh from interpolated tables, saturating arithmetic
// (fixed_point.hpp). Bit-exact between the host and the Cortex-M builds: every operation
// after input quantisation is integer, and the input and output conversions are single
// IEEE float operations.
//
// Memory: the state (lstm_state.hpp) in int16, inside the object; weights are read in
// place from the blob. No call allocates.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "turner/nn/lstm_engine.hpp"
#include "turner/nn/lstm_state.hpp"
#include "turner/nn/model_blob.hpp"

namespace turner::nn {

class FixedLstmCore {
 public:
  FixedLstmCore(const FixedLstmCore&) = delete;
  FixedLstmCore& operator=(const FixedLstmCore&) = delete;

  // Takes an int8_rows model that fits the storage and resets the state.
  std::optional<BindError> bind(const ModelView& model);

  [[nodiscard]] const ModelDims& dims() const { return model_.dims; }
  void reset();
  void load_input(std::span<const float, kInputs> input);
  void run_units(std::size_t layer, std::size_t first, std::size_t end);
  void finish_layer(std::size_t layer);
  void run_output();
  [[nodiscard]] std::span<const float, kOutputs> output() const { return output_; }
  [[nodiscard]] std::span<const float, kOutputs> output_normalised() const { return output_normalised_; }

  // Layer l's h_{t−1} (Q15) and c (Q(15−F).F), for inspection.
  [[nodiscard]] std::span<const std::int16_t> hidden(std::size_t layer) const;
  [[nodiscard]] std::span<const std::int16_t> cell(std::size_t layer) const;

 protected:
  explicit FixedLstmCore(std::span<std::int16_t> storage) : storage_(storage) {}
  ~FixedLstmCore() = default;

 private:
  std::span<std::int16_t> storage_;
  ModelView model_{};
  StateLayout<std::int16_t> state_{};
  std::array<float, kOutputs> output_{};
  std::array<float, kOutputs> output_normalised_{};
};

template <std::size_t MaxLayers, std::size_t MaxUnits>
class FixedLstm : private StateStorage<std::int16_t, lstm_state_values(MaxLayers, MaxUnits)>, public FixedLstmCore {
 public:
  static constexpr std::size_t kStateBytes = lstm_state_values(MaxLayers, MaxUnits) * sizeof(std::int16_t);
  FixedLstm() : FixedLstmCore(this->values) {}
};

}  // namespace turner::nn

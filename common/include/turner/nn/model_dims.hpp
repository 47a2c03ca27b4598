// Shape of the S2SM model (Sec. V-A, Fig. 10): a stack of LSTM layers and one fully
// connected layer. Input: the follower's θ, θ̇, τ_res of θ1, θ2, θ4–θ8 (21 values) and the
// commands (x, y, T), 24 values. Output: the next follower response (21, fed back in
// autoregressive use) and the next leader response (21), 42 values. Layer count and width
// are runtime values (from the model blob) bounded by the capacities here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace turner::nn {

inline constexpr std::size_t kResponseValues = 21;  // θ, θ̇, τ of the 7 learned joints
inline constexpr std::size_t kCommandValues = 3;    // x, y, T
inline constexpr std::size_t kInputs = kResponseValues + kCommandValues;
inline constexpr std::size_t kOutputs = 2 * kResponseValues;  // follower, then leader
inline constexpr std::size_t kFedBackOutputs = kResponseValues;
inline constexpr std::size_t kGates = 4;  // i, f, g, o

inline constexpr std::size_t kMaxLayers = 8;
inline constexpr std::size_t kMaxUnits = 256;
// The int8 kernels take four columns per step.
inline constexpr std::size_t kUnitMultiple = 4;

// int8 × int16 products summed in int32 over at most kMaxUnits + kMaxUnits columns never
// overflow: 512 · 127 · 32768 < 2^31. The on-target kernel relies on it (no saturation in
// the inner loop).
static_assert(2 * kMaxUnits * 127u * 32768u < 2147483648u);
static_assert(kInputs <= kMaxUnits && kInputs % kUnitMultiple == 0);

struct ModelDims {
  std::uint32_t layers = 0;
  std::uint32_t units = 0;

  [[nodiscard]] constexpr std::size_t layer_inputs(std::size_t layer) const { return layer == 0 ? kInputs : units; }
  // Columns of layer l's gate matrix: [x | h_{t−1}].
  [[nodiscard]] constexpr std::size_t layer_columns(std::size_t layer) const { return layer_inputs(layer) + units; }
  [[nodiscard]] constexpr std::size_t gate_rows() const { return kGates * units; }
  [[nodiscard]] constexpr std::size_t layer_weights(std::size_t layer) const {
    return gate_rows() * layer_columns(layer);
  }
  [[nodiscard]] constexpr std::size_t output_weights() const { return kOutputs * units; }

  // Multiply-accumulates of one unit (its four gate rows) and of the whole step: the cost
  // the slice scheduler budgets with.
  [[nodiscard]] constexpr std::uint32_t unit_macs(std::size_t layer) const {
    return static_cast<std::uint32_t>(kGates * layer_columns(layer));
  }
  [[nodiscard]] constexpr std::uint32_t output_macs() const { return static_cast<std::uint32_t>(output_weights()); }
  [[nodiscard]] constexpr std::uint32_t step_macs() const {
    std::uint32_t macs = output_macs();
    for (std::size_t l = 0; l < layers; ++l) macs += units * unit_macs(l);
    return macs;
  }
  [[nodiscard]] constexpr std::size_t parameters() const {
    std::size_t n = output_weights() + kOutputs;
    for (std::size_t l = 0; l < layers; ++l) n += layer_weights(l) + gate_rows();
    return n;
  }
  [[nodiscard]] constexpr bool within_capacity() const {
    return layers >= 1 && layers <= kMaxLayers && units >= kUnitMultiple && units <= kMaxUnits &&
           units % kUnitMultiple == 0;
  }
};

}  // namespace turner::nn

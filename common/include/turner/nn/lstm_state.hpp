// The recurrent state both inference paths keep, laid out in one array per engine:
// per layer [x | h_{t−1}] (the gate matrix's input columns, contiguous for the dot products)
// and c; then the top layer's new h, the output layer's input. A layer writes its new h
// straight into the next layer's x, and finish_layer copies it to its own h_{t−1}.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "turner/nn/model_dims.hpp"

namespace turner::nn {

constexpr std::size_t lstm_state_values(std::size_t layers, std::size_t units) {
  return (kInputs + 2 * units) + (layers - 1) * 3 * units + units;
}

// Pointers into a state array, for one model's dimensions.
template <typename T>
struct StateLayout {
  std::array<T*, kMaxLayers> xh{};  // layer l's [x | h_{t−1}]
  std::array<T*, kMaxLayers> c{};
  T* top = nullptr;

  // Layer l's new h goes to the next layer's x, or to top.
  [[nodiscard]] T* new_h(std::size_t layer, std::size_t layers) const {
    return layer + 1 < layers ? xh[layer + 1] : top;
  }

  static StateLayout carve(std::span<T> storage, const ModelDims& d) {
    StateLayout s;
    T* at = storage.data();
    for (std::size_t l = 0; l < d.layers; ++l) {
      s.xh[l] = at;
      at += d.layer_columns(l);
      s.c[l] = at;
      at += d.units;
    }
    s.top = at;
    return s;
  }
};

// Storage of an engine, declared before the engine's core so that it exists when the core
// is constructed over it.
template <typename T, std::size_t Values>
struct alignas(8) StateStorage {
  std::array<T, Values> values{};
};

}  // namespace turner::nn

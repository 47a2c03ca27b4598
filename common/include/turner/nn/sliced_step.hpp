// One model step spread over control ticks (Sec. IV-C: inference every 20 ms, control every
// 2 ms), so that no tick overruns. The step is cut into pieces: one unit of one layer (its
// four gate rows and cell update), or the output layer. Each tick runs whole pieces while
// their multiply-accumulates fit the tick's budget, and at least one, so every tick makes
// progress. With budget_for_ticks(d, n) a step always finishes within n ticks.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>

#include "turner/nn/lstm_engine.hpp"

namespace turner::nn {

// The largest piece: what a tick may run even when its budget is smaller.
constexpr std::uint32_t largest_piece_macs(const ModelDims& d) {
  std::uint32_t largest = d.output_macs();
  for (std::size_t l = 0; l < d.layers; ++l) largest = std::max(largest, d.unit_macs(l));
  return largest;
}

// A call that stops early has used more than budget − largest piece = ⌈step / ticks⌉, so
// ticks calls always complete the step.
constexpr std::uint32_t budget_for_ticks(const ModelDims& d, std::uint32_t ticks) {
  return (d.step_macs() + ticks - 1) / ticks + largest_piece_macs(d);
}

template <LstmEngine E>
class SlicedStep {
 public:
  explicit SlicedStep(E& engine) : engine_(engine) {}

  void start(std::span<const float, kInputs> input) {
    engine_.load_input(input);
    layer_ = 0;
    unit_ = 0;
    done_ = false;
  }

  // Returns the multiply-accumulates run.
  std::uint32_t run(std::uint32_t mac_budget) {
    const ModelDims& d = engine_.dims();
    std::uint32_t used = 0;
    while (!done_) {
      if (layer_ < d.layers) {
        const std::uint32_t cost = d.unit_macs(layer_);
        std::size_t n = (mac_budget > used ? mac_budget - used : 0) / cost;
        if (n == 0) {
          if (used > 0) break;
          n = 1;
        }
        n = std::min<std::size_t>(n, d.units - unit_);
        engine_.run_units(layer_, unit_, unit_ + n);
        unit_ += n;
        used += static_cast<std::uint32_t>(n) * cost;
        if (unit_ == d.units) {
          engine_.finish_layer(layer_);
          ++layer_;
          unit_ = 0;
        }
      } else {
        if (used > 0 && used + d.output_macs() > mac_budget) break;
        engine_.run_output();
        used += d.output_macs();
        done_ = true;
      }
    }
    return used;
  }

  [[nodiscard]] bool done() const { return done_; }

 private:
  E& engine_;
  std::size_t layer_ = 0;
  std::size_t unit_ = 0;
  bool done_ = true;
};

}  // namespace turner::nn

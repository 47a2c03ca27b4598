// The model size the firmware is built and budgeted for, and the share of a 2 ms control
// tick the sliced inference may take.
//
// The paper runs 8 × 200 on a PC. On a Cortex-M4F one 8 × 200 step is 4.1 M instructions,
// 451 K in each of ten ticks: five times the share below. 2 × 128 needs 411 K instructions
// a step (55 K in the worst of its nine ticks), 230 KB of flash and 1.6 KB of state, and on
// the synthetic demonstrations predicts better than 2 × 64 and 3 × 96 (validation MSE
// 2.3e-3 against 2.9e-3 and 3.5e-3 after 150 epochs); 4 × 128 would need 109 K
// instructions a tick. docs/results/2026-12-17-s2sm-model.md has the whole comparison.
#pragma once

#include <cstdint>

#include "turner/nn/model_dims.hpp"

namespace turner::nn {

inline constexpr ModelDims kEmbeddedDefault{2, 128};

// Instructions of one tick's inference slice: 2 ms at 168 MHz is 336 K cycles, of which the
// control tick needs about 2.3 K instructions; 80 K instructions at the 1.2–1.3 cycles an
// instruction of the SMLAD loop leave two thirds of the tick to control, communication and
// telemetry.
inline constexpr std::uint32_t kInferenceInstructionsPerTick = 80'000;

}  // namespace turner::nn

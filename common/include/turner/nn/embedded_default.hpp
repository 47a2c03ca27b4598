// The model size the firmware is built and budgeted for, and the share of a 2 ms control
// tick the sliced inference may take. The paper runs 8 × 200 on a PC; on a Cortex-M a
// smaller network has to do (README: "S2SM model size on the device", with the figures).
#pragma once

#include <cstdint>

#include "turner/nn/model_dims.hpp"

namespace turner::nn {

inline constexpr ModelDims kEmbeddedDefault{4, 128};

// Instructions of one tick's inference slice: 2 ms at 168 MHz is 336 K cycles, of which the
// control tick needs about 2.3 K instructions; this leaves more than half the tick to the
// control loop, communication and telemetry even at 2 cycles an instruction.
inline constexpr std::uint32_t kInferenceInstructionsPerTick = 80'000;

}  // namespace turner::nn

// The inference engine every device build carries: the fixed-point path sized for the
// embedded default (nn/embedded_default.hpp). A blob with more layers or units, or a float
// blob, is refused as the wrong shape.
#pragma once

#include "turner/nn/embedded_default.hpp"
#include "turner/nn/fixed_lstm.hpp"

namespace turner::firmware {

inline constexpr nn::ModelDims kEngineCapacity = nn::kEmbeddedDefault;
using DeviceEngine = nn::FixedLstm<kEngineCapacity.layers, kEngineCapacity.units>;

}  // namespace turner::firmware

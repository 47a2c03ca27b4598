// Min-max normalisation of every model input and output (Sec. V-A) to [−1, 1] over the
// training data's range, and back. The same formula on the host and on the device.
#pragma once

namespace turner::nn {

constexpr float normalise(float x, float min, float max) { return 2.0f * (x - min) / (max - min) - 1.0f; }
constexpr float denormalise(float y, float min, float max) { return min + (y + 1.0f) * 0.5f * (max - min); }

}  // namespace turner::nn

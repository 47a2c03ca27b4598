#include "turner/nn_host/min_max.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace turner::nn_host {
namespace {

void widen_if_empty(float& lo, float& hi) {
  if (hi - lo < 1e-6f * std::max(1.0f, std::max(std::abs(lo), std::abs(hi)))) {
    const float mid = 0.5f * (lo + hi);
    lo = mid - 1.0f;
    hi = mid + 1.0f;
  }
}

}  // namespace

MinMax fit_min_max(const std::vector<Sequence>& training) {
  MinMax m;
  m.input_min.fill(std::numeric_limits<float>::max());
  m.input_max.fill(std::numeric_limits<float>::lowest());
  m.output_min.fill(std::numeric_limits<float>::max());
  m.output_max.fill(std::numeric_limits<float>::lowest());
  for (const Sequence& s : training) {
    for (std::size_t k = 0; k < s.steps(); ++k) {
      for (std::size_t i = 0; i < nn::kInputs; ++i) {
        m.input_min[i] = std::min(m.input_min[i], s.input(k)[i]);
        m.input_max[i] = std::max(m.input_max[i], s.input(k)[i]);
      }
      for (std::size_t i = 0; i < nn::kOutputs; ++i) {
        m.output_min[i] = std::min(m.output_min[i], s.target(k)[i]);
        m.output_max[i] = std::max(m.output_max[i], s.target(k)[i]);
      }
    }
  }
  for (std::size_t i = 0; i < nn::kFedBackOutputs; ++i) {
    const float lo = std::min(m.input_min[i], m.output_min[i]);
    const float hi = std::max(m.input_max[i], m.output_max[i]);
    m.input_min[i] = m.output_min[i] = lo;
    m.input_max[i] = m.output_max[i] = hi;
  }
  for (std::size_t i = 0; i < nn::kInputs; ++i) widen_if_empty(m.input_min[i], m.input_max[i]);
  for (std::size_t i = 0; i < nn::kOutputs; ++i) widen_if_empty(m.output_min[i], m.output_max[i]);
  return m;
}

}  // namespace turner::nn_host

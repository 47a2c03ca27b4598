// Time constant of a sampled first-order step response: the time, from the step, at which
// the response first reaches 1 − e^(−1) of its final value, interpolated between samples.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

namespace turner::testing {

inline std::optional<double> time_constant(const std::vector<double>& response, double final_value, double period_s) {
  const double target = (1.0 - std::exp(-1.0)) * final_value;
  for (std::size_t k = 1; k < response.size(); ++k) {
    if ((response[k] - target) * (final_value > 0 ? 1 : -1) >= 0) {
      const double fraction = (target - response[k - 1]) / (response[k] - response[k - 1]);
      return (static_cast<double>(k - 1) + fraction) * period_s;
    }
  }
  return std::nullopt;
}

}  // namespace turner::testing

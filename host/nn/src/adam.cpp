#include "turner/nn_host/adam.hpp"

#include <cmath>

namespace turner::nn_host {

void adam_step(const AdamConfig& c, AdamState& s, std::span<float> parameters, std::span<const float> gradient) {
  if (s.m.size() != parameters.size()) {
    s.m.assign(parameters.size(), 0.0f);
    s.v.assign(parameters.size(), 0.0f);
    s.steps = 0;
  }
  ++s.steps;
  const double t = static_cast<double>(s.steps);
  const auto step =
      static_cast<float>(c.learning_rate * std::sqrt(1.0 - std::pow(c.beta2, t)) / (1.0 - std::pow(c.beta1, t)));
  const auto b1 = static_cast<float>(c.beta1), b2 = static_cast<float>(c.beta2);
  const auto eps = static_cast<float>(c.epsilon);
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const float g = gradient[i];
    s.m[i] = b1 * s.m[i] + (1.0f - b1) * g;
    s.v[i] = b2 * s.v[i] + (1.0f - b2) * g * g;
    parameters[i] -= step * s.m[i] / (std::sqrt(s.v[i]) + eps);
  }
}

}  // namespace turner::nn_host

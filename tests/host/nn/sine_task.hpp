// A small synthetic sequence task for trainer tests: three "follower" channels that are
// phases of a sinusoid whose frequency is the command, and three "leader" channels that
// lead them by a quarter period. The follower part is fed back, as in S2SM.
#pragma once

#include <cmath>
#include <vector>

#include "turner/nn_host/batch.hpp"
#include "turner/nn_host/parameters.hpp"

namespace turner::nn_host::sine {

inline NetShape shape(std::size_t layers, std::size_t units) {
  return {.inputs = 4, .outputs = 6, .fed_back = 3, .layers = layers, .units = units};
}

inline std::vector<SequenceData> sequences(std::size_t count, Eigen::Index steps, double phase0) {
  std::vector<SequenceData> out;
  for (std::size_t n = 0; n < count; ++n) {
    const double w = 0.15 + 0.25 * static_cast<double>(n) / static_cast<double>(count);
    const double phase = phase0 + 0.7 * static_cast<double>(n);
    SequenceData s{Eigen::MatrixXf(4, steps), Eigen::MatrixXf(6, steps)};
    const auto follower = [&](double t, Eigen::Index i) {
      return static_cast<float>(0.8 * std::sin(w * t + phase + 2.0 * static_cast<double>(i)));
    };
    for (Eigen::Index k = 0; k < steps; ++k) {
      const double t = static_cast<double>(k);
      for (Eigen::Index i = 0; i < 3; ++i) {
        s.inputs(i, k) = follower(t, i);
        s.targets(i, k) = follower(t + 1, i);
        s.targets(3 + i, k) = follower(t + 1 + 1.5707963 / w, i);
      }
      s.inputs(3, k) = static_cast<float>(4.0 * w - 1.0);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace turner::nn_host::sine

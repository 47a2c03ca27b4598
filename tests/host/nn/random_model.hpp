// Models and input sequences for blob and inference tests: initialised (untrained) S2SM
// networks, whose weights are as large as trained ones, over made-up physical ranges, and
// smooth random-walk inputs that stay near those ranges.
#pragma once

#include <array>
#include <random>
#include <vector>

#include "turner/nn_host/float_export.hpp"
#include "turner/nn_host/quantiser.hpp"
#include "turner/nn_host/sequence.hpp"
#include "turner/nn_host/training_data.hpp"

namespace turner::nn_host::test_models {

inline MinMax ranges() {
  MinMax m;
  for (std::size_t i = 0; i < nn::kInputs; ++i) {
    m.input_min[i] = -1.0f - 0.05f * static_cast<float>(i);
    m.input_max[i] = 2.0f + 0.1f * static_cast<float>(i);
  }
  for (std::size_t i = 0; i < nn::kOutputs; ++i) {
    m.output_min[i] = i < nn::kFedBackOutputs ? m.input_min[i] : -3.0f;
    m.output_max[i] = i < nn::kFedBackOutputs ? m.input_max[i] : 0.5f;
  }
  return m;
}

// Ranges that hold a model near a pose: θ of θ1, θ2, θ4…θ8 within ±theta_spread of it, θ̇
// within ±velocity, τ_res within ±torque (s2sm_io.hpp's order), the commands (x, y, T) in
// [command_min, command_max]; each output over its response value's input range.
struct PoseRanges {
  std::array<float, 7> theta;
  float theta_spread;
  float velocity;
  float torque;
  std::array<float, 3> command_min;
  std::array<float, 3> command_max;
};

inline MinMax ranges_around(const PoseRanges& r) {
  MinMax m;
  for (std::size_t j = 0; j < 7; ++j) {
    m.input_min[j] = r.theta[j] - r.theta_spread;
    m.input_max[j] = r.theta[j] + r.theta_spread;
    m.input_min[7 + j] = -r.velocity;
    m.input_max[7 + j] = r.velocity;
    m.input_min[14 + j] = -r.torque;
    m.input_max[14 + j] = r.torque;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    m.input_min[nn::kResponseValues + i] = r.command_min[i];
    m.input_max[nn::kResponseValues + i] = r.command_max[i];
  }
  for (std::size_t i = 0; i < nn::kOutputs; ++i) {
    m.output_min[i] = m.input_min[i % nn::kResponseValues];
    m.output_max[i] = m.input_max[i % nn::kResponseValues];
  }
  return m;
}

inline std::vector<Sequence> random_walks(std::size_t count, std::size_t steps, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> step(-0.05f, 0.05f);
  const MinMax m = ranges();
  std::vector<Sequence> out;
  for (std::size_t n = 0; n < count; ++n) {
    Sequence s;
    s.episode_id = "walk-" + std::to_string(n);
    std::array<float, nn::kInputs> x;
    for (std::size_t i = 0; i < nn::kInputs; ++i) x[i] = 0.5f * (m.input_min[i] + m.input_max[i]);
    for (std::size_t k = 0; k < steps; ++k) {
      for (std::size_t i = 0; i < nn::kInputs; ++i) {
        const float span = m.input_max[i] - m.input_min[i];
        x[i] = std::clamp(x[i] + step(rng) * span, m.input_min[i] - 0.1f * span, m.input_max[i] + 0.1f * span);
      }
      s.inputs.insert(s.inputs.end(), x.begin(), x.end());
      s.targets.insert(s.targets.end(), nn::kOutputs, 0.0f);
    }
    out.push_back(std::move(s));
  }
  return out;
}

inline std::vector<std::array<float, nn::kInputs>> first_inputs(const Sequence& s, std::size_t steps) {
  std::vector<std::array<float, nn::kInputs>> out(steps);
  for (std::size_t k = 0; k < steps; ++k) std::copy(s.input(k).begin(), s.input(k).end(), out[k].begin());
  return out;
}

inline Parameters<float> parameters(std::size_t layers, std::size_t units, std::uint64_t seed) {
  Parameters<float> p(NetShape::s2sm(layers, units));
  initialise(p, seed);
  return p;
}

inline std::vector<std::uint8_t> float_blob(const Parameters<float>& p, const std::vector<Sequence>& inputs) {
  return export_float_blob(p, ranges(), {0x1234, 7, 42, 0.01f, "test"}, first_inputs(inputs.front(), 4));
}

inline std::vector<std::uint8_t> int8_blob(const Parameters<float>& p, const std::vector<Sequence>& calibration) {
  const Calibration c = calibrate(p, normalise(calibration, ranges()));
  return export_int8_blob(p, ranges(), {0x1234, 7, 42, 0.01f, "test"}, choose_formats(c), c,
                          first_inputs(calibration.front(), 4));
}

}  // namespace turner::nn_host::test_models

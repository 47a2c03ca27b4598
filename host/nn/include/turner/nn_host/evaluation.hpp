// How well a model blob predicts, run through the same inference code the device runs:
//   recorded   the follower's recorded response as input at every step (what the model is
//              given on the robot, where the follower is measured)
//   fed back   from step 1 on, the model's own follower prediction as input: the S2SM
//              model run open loop, a whole episode generated from its start and commands
// and how closely two blobs (fixed point and float) agree on the same inputs.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "turner/nn_host/loaded_model.hpp"
#include "turner/nn_host/sequence.hpp"

namespace turner::nn_host {

struct ErrorStats {
  double max = 0.0;
  double sum_squares = 0.0;
  std::size_t count = 0;
  void add(double e) {
    max = std::max(max, std::abs(e));
    sum_squares += e * e;
    ++count;
  }
  [[nodiscard]] double rms() const { return count == 0 ? 0.0 : std::sqrt(sum_squares / static_cast<double>(count)); }
};

enum class InputSource { recorded, fed_back };

struct PredictionReport {
  std::array<ErrorStats, nn::kOutputs> physical;  // per output, in its unit
  ErrorStats leader_normalised;                   // the 21 leader outputs, normalised units
  ErrorStats all_normalised;                      // all 42 outputs: the training loss's units
};

// Outputs (steps × 42, physical units) of one sequence from a reset state.
std::vector<float> predict(LoadedModel& model, const Sequence& sequence, InputSource source);

PredictionReport evaluate(LoadedModel& model, const std::vector<Sequence>& sequences, InputSource source);

// Output differences of a and b on recorded inputs, in normalised units.
ErrorStats agreement(LoadedModel& a, LoadedModel& b, const std::vector<Sequence>& sequences);

// Each episode once, at phase offset 0: its full length, as recorded at 50 Hz.
std::vector<Sequence> whole_episodes(const std::vector<Sequence>& sequences);

}  // namespace turner::nn_host

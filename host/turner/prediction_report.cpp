#include "prediction_report.hpp"

#include <fmt/core.h>

#include "turner/nn/s2sm_io.hpp"

namespace turner::cli {

void print_leader_prediction(nn_host::LoadedModel& model, const std::vector<nn_host::Sequence>& episodes,
                             const std::string& title) {
  using nn_host::InputSource;
  const nn_host::PredictionReport recorded = nn_host::evaluate(model, episodes, InputSource::recorded);
  const nn_host::PredictionReport fed_back = nn_host::evaluate(model, episodes, InputSource::fed_back);
  fmt::print("{} ({} episodes, {} steps at 50 Hz): RMS error of the predicted leader response\n", title,
             episodes.size(), recorded.all_normalised.count / nn::kOutputs);
  fmt::print("  joint   follower recorded as input:          model's own follower fed back (open loop):\n");
  fmt::print("          theta [rad]  omega [rad/s] tau [N·m]  theta [rad]  omega [rad/s] tau [N·m]\n");
  constexpr std::size_t J = nn::kLearnedJointCount, L = nn::kFedBackOutputs;
  for (std::size_t k = 0; k < J; ++k) {
    fmt::print("  theta{}  {:>11.4f}  {:>12.4f}  {:>9.4f}  {:>11.4f}  {:>12.4f}  {:>9.4f}\n", nn::kLearnedJoints[k],
               recorded.physical[L + k].rms(), recorded.physical[L + J + k].rms(),
               recorded.physical[L + 2 * J + k].rms(), fed_back.physical[L + k].rms(),
               fed_back.physical[L + J + k].rms(), fed_back.physical[L + 2 * J + k].rms());
  }
  fmt::print(
      "  leader outputs, normalised units: RMS {:.4f}, max {:.4f} (recorded); RMS {:.4f}, max {:.4f} (fed back)\n",
      recorded.leader_normalised.rms(), recorded.leader_normalised.max, fed_back.leader_normalised.rms(),
      fed_back.leader_normalised.max);
}

}  // namespace turner::cli

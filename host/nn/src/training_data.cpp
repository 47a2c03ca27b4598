#include "turner/nn_host/training_data.hpp"

#include <algorithm>

#include "turner/nn/normalisation.hpp"
#include "turner/nn_host/episode_sequences.hpp"
#include "turner/nn_host/evaluation.hpp"

namespace turner::nn_host {

TrainingData prepare(const DemonstrationSplit& split, const MinMax* keep) {
  TrainingData d;
  d.source = split.source;
  d.training = to_sequences(split.training, "training");
  // Validation on one of each episode's downsampling phases, at a tenth of the cost: the ten
  // are the same motion sampled 2 ms apart. Over the 120 epochs of the original model the
  // first phase's loss is 0.4–3.5 % above all ten's, ranks the epochs alike (Spearman 0.999)
  // and picks the same one; the training itself does not depend on it.
  d.validation = whole_episodes(to_sequences(split.validation, "validation"));
  d.hash = dataset_hash(d.training, d.validation);
  d.normalisation = keep != nullptr ? *keep : fit_min_max(d.training);
  d.training_normalised = normalise(d.training, d.normalisation);
  d.validation_normalised = normalise(d.validation, d.normalisation);
  return d;
}

std::vector<SequenceData> normalise(const std::vector<Sequence>& sequences, const MinMax& m) {
  std::vector<SequenceData> out;
  for (const Sequence& s : sequences) {
    const auto steps = static_cast<Eigen::Index>(s.steps());
    SequenceData d{Eigen::MatrixXf(nn::kInputs, steps), Eigen::MatrixXf(nn::kOutputs, steps)};
    for (Eigen::Index k = 0; k < steps; ++k) {
      const auto step = static_cast<std::size_t>(k);
      for (std::size_t i = 0; i < nn::kInputs; ++i) {
        d.inputs(Eigen::Index(i), k) = nn::normalise(s.input(step)[i], m.input_min[i], m.input_max[i]);
      }
      for (std::size_t i = 0; i < nn::kOutputs; ++i) {
        d.targets(Eigen::Index(i), k) = nn::normalise(s.target(step)[i], m.output_min[i], m.output_max[i]);
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<std::array<float, nn::kInputs>> self_test_inputs(const TrainingData& data, std::size_t steps) {
  std::vector<std::array<float, nn::kInputs>> out;
  const Sequence& s = data.training.front();
  for (std::size_t k = 0; k < std::min(steps, s.steps()); ++k) {
    out.emplace_back();
    std::copy(s.input(k).begin(), s.input(k).end(), out.back().begin());
  }
  return out;
}

}  // namespace turner::nn_host

#include "turner/nn_host/batch.hpp"

#include <algorithm>

namespace turner::nn_host {

template <typename S>
Batch<S> make_batch(std::vector<const SequenceData*> sequences, double reference_steps) {
  // Stable, so that equal lengths keep the caller's (seeded, shuffled) order.
  std::stable_sort(sequences.begin(), sequences.end(),
                   [](const SequenceData* a, const SequenceData* b) { return a->inputs.cols() > b->inputs.cols(); });
  Batch<S> batch;
  batch.columns = sequences.size();
  batch.steps = sequences.empty() ? 0 : static_cast<std::size_t>(sequences.front()->inputs.cols());
  const Eigen::Index b = static_cast<Eigen::Index>(batch.columns);
  const Eigen::Index inputs = sequences.empty() ? 0 : sequences.front()->inputs.rows();
  const Eigen::Index outputs = sequences.empty() ? 0 : sequences.front()->targets.rows();
  batch.inputs.setZero(inputs, static_cast<Eigen::Index>(batch.steps) * b);
  batch.targets.setZero(outputs, static_cast<Eigen::Index>(batch.steps) * b);
  batch.active.assign(batch.steps, 0);
  for (Eigen::Index j = 0; j < b; ++j) {
    const SequenceData& s = *sequences[static_cast<std::size_t>(j)];
    for (Eigen::Index t = 0; t < s.inputs.cols(); ++t) {
      batch.inputs.col(t * b + j) = s.inputs.col(t).template cast<S>();
      batch.targets.col(t * b + j) = s.targets.col(t).template cast<S>();
      ++batch.active[static_cast<std::size_t>(t)];
    }
    batch.values += static_cast<std::size_t>(s.targets.size());
  }
  if (reference_steps > 0.0) {
    batch.weights.resize(b);
    for (Eigen::Index j = 0; j < b; ++j) {
      batch.weights(j) =
          static_cast<S>(reference_steps / static_cast<double>(sequences[static_cast<std::size_t>(j)]->inputs.cols()));
    }
  }
  return batch;
}

double mean_steps(const std::vector<const SequenceData*>& sequences) {
  if (sequences.empty()) return 0.0;
  double steps = 0.0;
  for (const SequenceData* s : sequences) steps += static_cast<double>(s->inputs.cols());
  return steps / static_cast<double>(sequences.size());
}

template Batch<float> make_batch(std::vector<const SequenceData*>, double);
template Batch<double> make_batch(std::vector<const SequenceData*>, double);

}  // namespace turner::nn_host

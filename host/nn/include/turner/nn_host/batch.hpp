// Sequences of a mini-batch side by side: column t·B + j holds step t of sequence j. The
// sequences are sorted longest first, so the ones still running at step t are the first
// active[t] columns and every matrix product at t takes one contiguous block.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace turner::nn_host {

// A normalised sequence: one column per 50 Hz step.
struct SequenceData {
  Eigen::MatrixXf inputs;   // inputs × steps
  Eigen::MatrixXf targets;  // outputs × steps
};

template <typename S>
struct Batch {
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  std::size_t columns = 0;
  std::size_t steps = 0;
  std::vector<std::size_t> active;  // per step
  std::size_t values = 0;           // target values over all valid steps
  Matrix inputs;
  Matrix targets;
};

template <typename S>
Batch<S> make_batch(std::vector<const SequenceData*> sequences);

}  // namespace turner::nn_host

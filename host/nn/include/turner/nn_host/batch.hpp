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
  // Per column (sequence, longest first): the factor on its squared errors. Empty: all 1.
  Eigen::Matrix<S, 1, Eigen::Dynamic> weights;
  Matrix inputs;
  Matrix targets;
};

// reference_steps > 0 weighs each sequence by reference_steps / its steps: each sequence's
// squared errors then count as much as any other's, whatever its length, and with the
// reference the batch's mean length the weighted values still add up to `values`.
template <typename S>
Batch<S> make_batch(std::vector<const SequenceData*> sequences, double reference_steps = 0.0);

// The mean number of steps of the sequences (0 for none).
double mean_steps(const std::vector<const SequenceData*>& sequences);

}  // namespace turner::nn_host

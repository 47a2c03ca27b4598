// Mini-batch training of the S2SM network (Sec. V-A): MSE loss, Adam, batches of 100
// sequences by default, shuffled each epoch; after each epoch the validation loss, the best
// parameters so far kept, and a stop once it has not improved for `patience` epochs.
//
// Both cores: each mini-batch is split into `threads` shards (longest sequences dealt out in
// turn, so the shards take equal time), each shard runs forward and backward on its own
// thread and workspace, and the shard gradients are summed in shard order. The result
// depends on the seed and the thread count only, never on timing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "turner/nn_host/adam.hpp"
#include "turner/nn_host/batch.hpp"
#include "turner/nn_host/min_max.hpp"
#include "turner/nn_host/parameters.hpp"

namespace turner::nn_host {

struct TrainConfig {
  std::size_t layers = 2;
  std::size_t units = 64;
  std::size_t batch_size = 100;
  double learning_rate = 3e-3;
  std::size_t max_epochs = 1000;
  std::size_t patience = 100;  // epochs without a better validation loss before stopping
  // α of the S2SM feedback (bptt.hpp). Half and half by default: with α = 1 (the model's
  // whole follower prediction fed back) training on the synthetic demonstrations stalls near
  // the targets' variance (validation MSE 0.13–0.19, warm-up or not), with α = 0.5 it
  // reaches 2.0e-3 in 300 epochs (docs/results/2026-12-15-s2sm-training.md).
  double feedback = 0.5;
  // α rises linearly from 0 over these first epochs: the network first learns the one-step
  // prediction from recorded inputs, then comes to rely on its own. Started at full
  // feedback, an untrained network feeds itself noise and the loss stalls near the
  // variance of the targets. Validation always uses the full α.
  std::size_t feedback_warmup_epochs = 20;
  bool through_feedback = true;  // backpropagate along the fed-back predictions
  double clip_norm = 1.0;        // global gradient norm limit; 0 turns clipping off
  // Standard deviation (normalised units) of white noise added to the recorded follower
  // response in the training inputs, fresh every epoch; validation sees none. In closed loop
  // the model meets follower states a little off the demonstrations; with noisy inputs it
  // learns to keep to the task from its commands and its own state rather than copy the
  // trend of the input. 0 turns it off.
  double input_noise = 0.0;
  // Standard deviation (normalised units) of one offset per sequence and epoch added to the
  // position commands (x, y: the two inputs after the follower response). The demonstrations
  // hold two values of each; smoothed over nearby commands, the model's path between them
  // comes out as the blend of its neighbours' rather than as one of them. 0 turns it off.
  double position_noise = 0.0;
  // Standard deviation (normalised units) of one offset per sequence and epoch on each
  // follower input: a follower displaced as a whole, whose path no longer tells where the
  // task goes, so that the commands must. 0 turns it off.
  double offset_noise = 0.0;
  // Half-width [rad] of the uniform spread of δ by which each sequence is turned about the
  // base in each epoch (base_yaw_rotation.hpp), with its position command: paths for the
  // positions between the demonstrated ones. 0 turns it off; otherwise the trainer needs
  // the normalisation the sequences were made with.
  double yaw_spread_rad = 0.0;
  // Every sequence's loss counted alike, its squared errors weighted by the inverse of its
  // length (make_batch), in training and validation. Unweighted, a step is a step and a
  // 13 s episode outweighs a 4 s one threefold: a dataset of autonomous trials at all speeds
  // then teaches mostly the slow motion, and its validation loss sees mostly that.
  bool equal_sequences = false;
  std::uint64_t seed = 1;
  std::size_t threads = 2;
};

struct EpochRecord {
  std::size_t epoch = 0;  // 1-based
  double training_loss = 0.0;
  double validation_loss = 0.0;
  double seconds = 0.0;
};

// Everything a checkpoint holds: training continues from it exactly as if never stopped.
struct TrainingState {
  TrainConfig config;
  NetShape shape;
  std::uint64_t dataset_hash = 0;
  Parameters<float> parameters;
  Parameters<float> best;
  AdamState adam;
  std::uint64_t rng_state = 0;
  std::size_t epoch = 0;  // completed epochs
  std::size_t best_epoch = 0;
  double best_validation_loss = std::numeric_limits<double>::infinity();
  std::vector<EpochRecord> history;
};

TrainingState fresh_training(const TrainConfig& config, const NetShape& shape, std::uint64_t dataset_hash);

class Trainer {
 public:
  // The sequences must outlive the trainer. normalisation: the ranges the sequences were
  // normalised with, needed for the turn about the base (throws std::invalid_argument when
  // the config asks for it without).
  Trainer(const std::vector<SequenceData>& training, const std::vector<SequenceData>& validation, TrainingState state,
          const MinMax* normalisation = nullptr);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  EpochRecord run_epoch();
  [[nodiscard]] bool finished() const;
  [[nodiscard]] const TrainingState& state() const { return state_; }

  // MSE in normalised units over the sequences, with the full training feedback α.
  double loss(const Parameters<float>& parameters, const std::vector<SequenceData>& sequences);

  // α in the given (1-based) epoch.
  [[nodiscard]] double feedback_in_epoch(std::size_t epoch) const;

 private:
  struct Shard;
  // Mean of the shard losses; the summed gradient in gradient_.
  double batch_gradient(const std::vector<const SequenceData*>& batch, float feedback);
  // The batch's sequences with the training noise added, seeded by the epoch and
  // each sequence's place in the training set, so independent of batching and threads.
  std::vector<SequenceData> with_training_noise(const std::vector<const SequenceData*>& batch) const;
  std::vector<std::vector<const SequenceData*>> deal(std::vector<const SequenceData*> sequences) const;

  const std::vector<SequenceData>& training_;
  const std::vector<SequenceData>& validation_;
  TrainingState state_;
  std::optional<MinMax> normalisation_;
  std::vector<std::unique_ptr<Shard>> shards_;
  Parameters<float> gradient_;
};

}  // namespace turner::nn_host

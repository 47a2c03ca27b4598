// The paper's self-supervised protocol (Sec. V) as a run's settings: the evaluation grid,
// the collection rule of each round, the training lengths, and what else a run includes
// (the float model for comparison, the labelling ablation, the untrained objects).
//   embedded   the default: the embedded 2 × 128 model, the paper's grid and counts, training
//              lengths that fit the whole run in 45 minutes on two cores
//   paper      the paper's 8 × 200 model and long training (hours)
//   quick      a small grid (4 positions × 3 times × 1 mass × 1 trial), short training
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "turner/nn_host/trainer.hpp"
#include "turner/selfsup/grid.hpp"

namespace turner::selfsup {

// Which of the run's trainings: the original model's from the demonstrations, round 2's
// fine-tuning, or another fine-tuning (round 1, its ablation, the untrained objects).
enum class Training : std::uint8_t { original, fine_tune, round2 };

struct TrainingLength {
  std::size_t max_epochs;
  std::size_t patience;
};

struct Protocol {
  std::string preset;
  std::vector<sil::GridPosition> positions;
  std::vector<double> times_s;
  std::vector<double> masses_kg;
  int trials = 3;        // per pattern in an evaluation
  int successes = 3;     // a collection tops each once-successful pattern up to this
  int max_attempts = 9;  // ... trying at most this often, evaluation trials included
  // Of each pattern's successes in order, how many go to training before the rest go to
  // validation: the paper split round 1 2 : 1 (200 : 100) and round 2 1 : 2 (180 : 360).
  std::vector<int> training_share = {2, 1};
  std::size_t layers = 2;
  std::size_t units = 128;
  // Mini-batches of 25 sequences, not the paper's 100: on the demonstrations that is 10 Adam
  // steps an epoch instead of 3, so the same validation loss comes in far fewer epochs at the
  // same time per epoch (docs/results/2026-12-15-s2sm-training.md).
  std::size_t batch = 25;
  TrainingLength original{120, 30};
  TrainingLength fine_tune{6, 3};
  // Round 2's fine-tuning, on about twice round 1's data: its validation loss still falls
  // after 6 epochs, so it gets 12. Round 1 stays at 6, because a longer round 1 left round 2
  // worse (docs/results/2026-12-17-selfsup-v13.md).
  TrainingLength round2_fine_tune{12, 6};
  double learning_rate = 3e-3;
  // A fine-tuning starts from a model that already does the task, so it takes smaller steps:
  // at this rate its loss and timing error keep falling through its epochs, where at 1e-3 the
  // best epoch was the first (docs/results/2026-12-17-selfsup-v13.md).
  double fine_tune_learning_rate = 3e-4;
  // Noise on the training inputs (nn_host::TrainConfig, normalised units): white noise on the
  // follower response, an offset per sequence on it, and an offset per sequence on the
  // position commands. Without them the model continues the trend of its input and, in closed
  // loop, stalls in the demonstrations' pauses and misses the scoop. These values spread the
  // original model's successes over more of the grid rather than maximising them, because a
  // round only learns where a model already succeeds sometimes
  // (docs/results/2026-12-15-s2sm-training.md).
  double input_noise = 0.2;
  double position_noise = 0.3;
  double offset_noise = 0.15;
  // Each training sequence turned about the base by up to this angle each epoch, its
  // position command with it (nn_host::TrainConfig::yaw_spread_rad); 0: none. It gives the
  // original model the positions between the demonstrated ones; 0.16 rad did best of the
  // spreads tried (docs/results/2026-12-15-s2sm-training.md).
  double yaw_spread_rad = 0.16;
  // Whether the fine-tunings keep the position offset and the turn about the base. Both stand
  // in for positions the demonstrations lack; a round's data holds autonomous successes at
  // every grid position, and there they blend one position's path with its neighbours'
  // (docs/results/2026-12-17-selfsup-v13.md).
  bool fine_tune_position_augmentation = false;
  // Every training sequence's loss counted alike whatever its length (nn_host::TrainConfig::
  // equal_sequences), in the fine-tunings.
  bool equal_sequences = false;
  bool float_comparison = true;
  bool ablation = true;
  bool untrained_objects = true;
  int untrained_trials = 3;
  std::uint64_t seed = 1;

  [[nodiscard]] std::vector<sil::ObjectSpec> pancakes() const;
  [[nodiscard]] nn_host::TrainConfig train_config(Training training, int threads) const;
};

// Throws std::invalid_argument naming the presets for an unknown one.
Protocol preset(const std::string& name);

}  // namespace turner::selfsup

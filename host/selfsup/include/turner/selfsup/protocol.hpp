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
  // Mini-batches of 25 sequences, not the paper's 100: on the 230 training sequences of the
  // demonstrations that is 10 Adam steps an epoch instead of 3, and the same validation loss
  // (3.4e-3) after 60 epochs instead of about 190, for the same time per epoch; in closed
  // loop after 60 epochs 17.7 % against 5.6 % (one trial per cell of the grid).
  std::size_t batch = 25;
  TrainingLength original{120, 30};
  TrainingLength fine_tune{6, 3};
  // Round 2's fine-tuning, on about twice round 1's data. On runs/selfsup-v10's round-2 data
  // its validation loss still fell at the 6th epoch (1.134e-3) and at the 12th (1.096e-3);
  // retrained 12 epochs, round 2 succeeded in 88.2 % instead of 85.5 %, its mean |t_f − T|
  // 0.09 s instead of 0.15 s. Round 1's loss also still falls at its 6th epoch, and at 12 round
  // 1 alone succeeds more often (87.4 % against 83.3 %), but round 2 fine-tuned from it then
  // reaches only 82.8 % (runs/diag-v12-all12, docs/selfsup.md): round 1 stays at 6.
  TrainingLength round2_fine_tune{12, 6};
  double learning_rate = 3e-3;
  // A fine-tuning starts from a model that already does the task; at 1e-3 round 2 (on
  // runs/selfsup-v9's data, without the position augmentation) reached its best validation
  // loss after 1 of its epochs (1.22e-3) and kept round 1's timing (mean |t_f − T| 0.22 s);
  // at 3e-4 its loss fell through all 6 (1.18e-3) and the timing error to 0.13 s.
  double fine_tune_learning_rate = 3e-4;
  // Noise on the training inputs (nn_host::TrainConfig, normalised units): white noise on the
  // follower response, an offset per sequence on it, and an offset per sequence on the
  // position commands. Without them the model learns to continue the trend of its input: in
  // closed loop, where the follower is a little off the demonstrations, it stalls in the slow
  // demonstrations' pauses and misses the scoop, and between the demonstrated positions it
  // follows the nearest corner's path. One trial per cell of the grid, the original model:
  // no noise 19.7 %; white 0.1 52.0 %, 0.2 57.1 % (middle column 0 of 66 both); with the
  // position offset 0.3 58.6 % (3 of 66 in the middle column); with the follower offset 0.15
  // as well 52.5 % (8 of 66) — the defaults, because a round only learns where a model
  // already succeeds sometimes.
  double input_noise = 0.2;
  double position_noise = 0.3;
  double offset_noise = 0.15;
  // Each training sequence turned about the base by up to this angle each epoch, its
  // position command with it (nn_host::TrainConfig::yaw_spread_rad); 0: none. The original
  // model, one trial per cell of the grid (two training seeds): 0.16 rad 79.8 % and 80.3 %
  // (the middle column 54 and 57 of 66), 0.12 rad 75.3 %, 0.08 rad 59.6 %, 0.20 rad 58.1 %,
  // none 51.0 % (the middle column 3 of 66).
  double yaw_spread_rad = 0.16;
  // Whether the fine-tunings keep the position offset and the turn about the base. Both stand
  // in for positions the demonstrations lack; a round's data holds autonomous successes at
  // every grid position, and there they blend one position's path with its neighbours'.
  // Round 2 with them (runs/selfsup-v7): 77.6 %, the left column at T = 4–6 s 0 of 36 (left,
  // lower left; round 1 33), the pancake missed beside its edge; retrained without them on the
  // same data (runs/selfsup-v9): 88.2 %, the left column 36 of 36.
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

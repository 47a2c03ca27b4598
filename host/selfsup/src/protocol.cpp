#include "turner/selfsup/protocol.hpp"

#include <stdexcept>

namespace turner::selfsup {

std::vector<sil::ObjectSpec> Protocol::pancakes() const {
  std::vector<sil::ObjectSpec> out;
  for (const double m : masses_kg) out.push_back(sil::object_spec(sil::ObjectKind::pancake, m));
  return out;
}

nn_host::TrainConfig Protocol::train_config(Training training, int threads) const {
  const bool fine_tuning = training != Training::original;
  nn_host::TrainConfig c;
  c.layers = layers;
  c.units = units;
  c.learning_rate = fine_tuning ? fine_tune_learning_rate : learning_rate;
  c.batch_size = batch;
  c.input_noise = input_noise;
  c.position_noise = position_noise;
  c.offset_noise = offset_noise;
  c.yaw_spread_rad = yaw_spread_rad;
  c.equal_sequences = fine_tuning && equal_sequences;
  if (fine_tuning && !fine_tune_position_augmentation) {
    c.position_noise = 0.0;
    c.yaw_spread_rad = 0.0;
  }
  const TrainingLength& length = training == Training::original ? original
                                 : training == Training::round2 ? round2_fine_tune
                                                                : fine_tune;
  c.max_epochs = length.max_epochs;
  c.patience = length.patience;
  // A fine-tuned model already relies on its own predictions: no warm-up from teacher forcing.
  if (fine_tuning) c.feedback_warmup_epochs = 0;
  c.seed = seed;
  c.threads = static_cast<std::size_t>(threads);
  return c;
}

Protocol preset(const std::string& name) {
  Protocol p;
  p.preset = name;
  p.positions.assign(sil::kAllPositions.begin(), sil::kAllPositions.end());
  p.times_s = {3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  p.masses_kg = {0.030, 0.090};
  if (name == "embedded") return p;
  if (name == "paper") {
    p.layers = 8;
    p.units = 200;
    p.batch = 100;
    p.original = {8000, 500};
    p.fine_tune = {25000, 500};
    p.round2_fine_tune = p.fine_tune;
    return p;
  }
  if (name == "quick") {
    p.positions = {sil::GridPosition::upper_left, sil::GridPosition::center, sil::GridPosition::right,
                   sil::GridPosition::lower};
    p.times_s = {4, 7, 10};
    p.masses_kg = {0.030};
    p.trials = 1;
    p.max_attempts = 3;
    p.original = {40, 10};
    p.fine_tune = {3, 2};
    p.round2_fine_tune = p.fine_tune;
    p.untrained_trials = 1;
    return p;
  }
  throw std::invalid_argument("unknown preset " + name + ": use embedded (the default), paper or quick");
}

}  // namespace turner::selfsup

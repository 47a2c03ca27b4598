// Checkpoints of a training run: the whole TrainingState (parameters, best parameters, Adam
// moments, the shuffling generator, epoch counters, loss history), so that a run stopped at
// any point continues exactly as if it had not been. Written to a temporary file and then
// renamed over the old one, so an interruption mid-write leaves the previous checkpoint
// intact. A little-endian binary file with a magic, a version and a CRC-32.
#pragma once

#include <filesystem>

#include "turner/nn_host/trainer.hpp"

namespace turner::nn_host {

void save_checkpoint(const TrainingState& state, const std::filesystem::path& path);

// Throws std::runtime_error naming the file and what is wrong with it.
TrainingState load_checkpoint(const std::filesystem::path& path);

}  // namespace turner::nn_host

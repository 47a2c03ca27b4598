// Where `turner train` and `turner quantize` take their demonstrations from. Until the SIL
// world records episodes (and the dataset reader reads them), the one source is the
// synthetic stand-in; a dataset folder with its manifest's train/validation split is the
// source to come, and joins here.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <vector>

#include "turner/nn_host/demonstrations.hpp"

namespace turner::cli {

struct DemonstrationSource {
  bool synthetic = false;
  std::uint64_t synthetic_seed = 1;
  std::vector<double> completion_times_s = {4.0, 8.0, 12.0};

  void add_options(CLI::App& cmd);
  // Throws std::invalid_argument when no source was chosen.
  [[nodiscard]] nn_host::DemonstrationSplit load() const;
};

}  // namespace turner::cli

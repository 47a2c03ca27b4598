#include "demonstration_source.hpp"

#include <stdexcept>

#include "turner/nn_host/synthetic_demonstrations.hpp"

namespace turner::cli {

void DemonstrationSource::add_options(CLI::App& cmd) {
  cmd.add_flag("--synthetic", synthetic,
               "synthetic scoop-and-carry demonstrations: 4 positions x completion times x 2 masses x 2 trials, "
               "first trials for training, second for validation");
  cmd.add_option("--synthetic-seed", synthetic_seed, "seed of the synthetic demonstrations")->capture_default_str();
  cmd.add_option("--completion-times", completion_times_s, "commanded completion times T of the synthetic set [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

nn_host::DemonstrationSplit DemonstrationSource::load() const {
  if (!synthetic) {
    throw std::invalid_argument(
        "no demonstrations chosen: pass --synthetic (recorded SIL episodes are not readable by this build yet)");
  }
  nn_host::SyntheticOptions o;
  o.seed = synthetic_seed;
  o.completion_times_s = completion_times_s;
  return nn_host::synthetic_demonstrations(o);
}

}  // namespace turner::cli

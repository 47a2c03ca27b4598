#include "quantize_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <stdexcept>

#include "demonstration_source.hpp"
#include "prediction_report.hpp"
#include "turner/nn_host/byte_io.hpp"
#include "turner/nn_host/evaluation.hpp"
#include "turner/nn_host/float_export.hpp"
#include "turner/nn_host/quantiser.hpp"
#include "turner/nn_host/training_data.hpp"

namespace turner::cli {
namespace {

struct Options {
  DemonstrationSource source;
  std::string model;
  std::string out;
};

void run(const Options& o) {
  nn_host::LoadedModel float_model = nn_host::LoadedModel::from_file(o.model);
  const nn_host::TrainingData data = nn_host::prepare(o.source.load());
  const nn_host::Quantised q = nn_host::quantise(float_model.view(), o.model, data);
  const std::vector<std::uint8_t>& blob = q.blob;
  const nn_host::Calibration& calibration = q.calibration;
  const nn_host::FixedFormats& formats = q.formats;
  nn_host::write_file_atomically(o.out, blob);

  fmt::print("calibrated on {} training sequences: |input| ≤ {:.3f} (normalised) → inputs stored as x/2^{}\n",
             data.training.size(), calibration.max_abs_input, formats.input_headroom_log2);
  for (std::size_t l = 0; l < formats.cell_frac_bits.size(); ++l) {
    fmt::print("  layer {}: |c| ≤ {:.3f} → cell state Q{}.{}\n", l + 1, calibration.max_abs_cell[l],
               15 - formats.cell_frac_bits[l], formats.cell_frac_bits[l]);
  }
  nn_host::LoadedModel fixed_model(blob);
  const nn::SelfTestResult self_test = fixed_model.self_test();
  fmt::print("{}: {} bytes (float model: {} bytes), self-test {} ({} steps, bit-exact)\n", o.out, blob.size(),
             float_model.bytes().size(), self_test.passed ? "passed" : "FAILED", self_test.steps);
  const auto episodes = nn_host::whole_episodes(data.validation);
  const nn_host::ErrorStats diff = nn_host::agreement(fixed_model, float_model, episodes);
  fmt::print(
      "fixed point vs float on the {} validation episodes, recorded inputs ({} outputs): max |error| {:.2e}, "
      "RMS {:.2e} (normalised units)\n",
      episodes.size(), diff.count, diff.max, diff.rms());
  print_leader_prediction(fixed_model, episodes, "\nfixed-point model, validation demonstrations");
}

}  // namespace

void add_quantize_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("quantize", "Quantise a float model blob to int8 weights / int16 state");
  cmd->add_option("model", o->model, "float model blob written by `turner train`")
      ->required()
      ->check(CLI::ExistingFile);
  o->source.add_options(*cmd);
  cmd->add_option("--out", o->out, "the fixed-point model blob to write")->required();
  cmd->callback([o] { run(*o); });
}

}  // namespace turner::cli

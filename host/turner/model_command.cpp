#include "model_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <stdexcept>

#include "turner/nn/lstm_state.hpp"
#include "turner/nn/sliced_step.hpp"
#include "turner/nn_host/loaded_model.hpp"

namespace turner::cli {
namespace {

const char* scheme_name(nn::blob::Scheme s) {
  return s == nn::blob::Scheme::float32 ? "float32" : "int8 weights (one scale per row), int16 activations and cell";
}

void info(const std::string& path) {
  nn_host::LoadedModel model = nn_host::LoadedModel::from_file(path);
  const nn::ModelView& v = model.view();
  const nn::ModelDims& d = v.dims;
  const bool int8 = v.scheme == nn::blob::Scheme::int8_rows;
  fmt::print("{}: turner model blob, format version {}, {} bytes, CRC-32 {:08x}\n", path, nn::blob::kFormatVersion,
             v.total_bytes, v.crc);
  fmt::print("  model      S2SM LSTM {} layers x {} units + fully connected; {} inputs, {} outputs ({} fed back)\n",
             d.layers, d.units, nn::kInputs, nn::kOutputs, nn::kFedBackOutputs);
  fmt::print("  scheme     {}\n", scheme_name(v.scheme));
  if (int8) {
    fmt::print("  formats    inputs x/2^{} in Q15; cell state per layer:", v.input_headroom_log2);
    for (std::size_t l = 0; l < d.layers; ++l) {
      fmt::print(" Q{}.{}", 15 - v.layers[l].cell_frac_bits, v.layers[l].cell_frac_bits);
    }
    fmt::print("\n");
  }
  fmt::print("  size       {} parameters; {} multiply-accumulates per step; state {} bytes\n", d.parameters(),
             d.step_macs(), nn::lstm_state_values(d.layers, d.units) * (int8 ? 2 : 4));
  fmt::print("  slicing    largest piece {} MACs; within 10 ticks of 2 ms at most {} MACs per tick\n",
             nn::largest_piece_macs(d), nn::budget_for_ticks(d, 10));
  fmt::print("  trained    on '{}' (dataset hash {:016x}), seed {}, best epoch {}, validation MSE {:.4e}\n",
             v.provenance.source.data(), v.provenance.dataset_hash, v.provenance.seed, v.provenance.epochs,
             v.provenance.validation_loss);
  const nn::SelfTestResult t = model.self_test();
  fmt::print("  self-test  {} steps, max error {:.3g} (tolerance {:.3g}, normalised units): {}\n", t.steps, t.max_error,
             v.test.tolerance, t.passed ? "passed" : "FAILED");
  if (!t.passed) throw std::runtime_error("the model's self-test failed: do not load it on a device");
}

}  // namespace

void add_model_command(CLI::App& app) {
  CLI::App* model = app.add_subcommand("model", "Model blobs");
  model->require_subcommand(1);
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = model->add_subcommand("info", "Check a model blob and show what it holds");
  cmd->add_option("file", *path, "model blob")->required()->check(CLI::ExistingFile);
  cmd->callback([path] { info(*path); });
}

}  // namespace turner::cli

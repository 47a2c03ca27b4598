#include "turner/nn_host/training_run.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "turner/nn_host/byte_io.hpp"
#include "turner/nn_host/checkpoint.hpp"
#include "turner/nn_host/float_export.hpp"
#include "turner/nn_host/loss_curve.hpp"

namespace turner::nn_host {
namespace {

TrainingState starting_state(const TrainingData& data, const RunOptions& o) {
  const std::filesystem::path checkpoint = o.folder / kCheckpointFile;
  if (!o.resume) {
    if (std::filesystem::exists(checkpoint)) {
      throw std::invalid_argument(
          fmt::format("{} already holds a training run: pass --resume to continue it, or "
                      "choose another output folder",
                      o.folder.string()));
    }
    TrainingState s = fresh_training(o.config, NetShape::s2sm(o.config.layers, o.config.units), data.hash);
    if (o.initial) {
      if (!(o.initial->shape() == s.parameters.shape())) {
        throw std::invalid_argument(
            fmt::format("the model to fine-tune is not {} x {}", o.config.layers, o.config.units));
      }
      s.parameters = *o.initial;
      s.best = *o.initial;
    }
    return s;
  }
  if (!std::filesystem::exists(checkpoint)) {
    throw std::invalid_argument(
        fmt::format("{} holds no checkpoint to resume: train without --resume first", o.folder.string()));
  }
  TrainingState s = load_checkpoint(checkpoint);
  if (s.dataset_hash != data.hash) {
    throw std::invalid_argument(
        fmt::format("{} was trained on other data (dataset hash {:016x}, this data {:016x}): resume with the same "
                    "demonstrations, or start a new run in another folder",
                    checkpoint.string(), s.dataset_hash, data.hash));
  }
  if (o.max_epochs) s.config.max_epochs = *o.max_epochs;
  if (o.patience) s.config.patience = *o.patience;
  return s;
}

}  // namespace

BlobProvenance provenance_of(const TrainingState& s, const std::string& source) {
  return {s.dataset_hash, s.config.seed, static_cast<std::uint32_t>(s.best_epoch),
          static_cast<float>(s.best_validation_loss), source};
}

RunResult run_training(const TrainingData& data, const RunOptions& o) {
  std::filesystem::create_directories(o.folder);
  Trainer trainer(data.training_normalised, data.validation_normalised, starting_state(data, o), &data.normalisation);
  std::size_t epochs_now = 0;
  while (!trainer.finished() && (!o.epochs_now || epochs_now < *o.epochs_now)) {
    const EpochRecord record = trainer.run_epoch();
    ++epochs_now;
    save_checkpoint(trainer.state(), o.folder / kCheckpointFile);
    write_loss_csv(o.folder / "loss.csv", trainer.state().history);
    if (o.progress) o.progress(record, trainer.state());
  }

  RunResult result;
  result.state = trainer.state();
  result.finished = trainer.finished();
  result.model = o.folder / kFloatModelFile;
  const std::vector<std::uint8_t> blob = export_float_blob(
      result.state.best, data.normalisation, provenance_of(result.state, data.source), self_test_inputs(data));
  write_file_atomically(result.model.string(), blob);
  const NetShape& s = result.state.shape;
  result.plot_problem = plot_loss_png(o.folder / "loss.csv", o.folder / "loss.png", result.state.best_epoch,
                                      fmt::format("S2SM LSTM {} x {}, {}", s.layers, s.units, data.source));
  return result;
}

}  // namespace turner::nn_host

#include "train_command.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <memory>
#include <thread>

#include "demonstration_source.hpp"
#include "prediction_report.hpp"
#include "turner/nn_host/evaluation.hpp"
#include "turner/nn_host/training_run.hpp"

namespace turner::cli {
namespace {

struct Options {
  DemonstrationSource source;
  nn_host::RunOptions run;
  std::size_t max_epochs = 0;
  std::size_t patience = 0;
  std::size_t epochs_now = 0;
  std::size_t report_every = 10;
};

void run(Options& o, const CLI::App& cmd) {
  const nn_host::TrainingData data = nn_host::prepare(o.source.load());
  nn_host::RunOptions& r = o.run;
  r.config.max_epochs = o.max_epochs;
  r.config.patience = o.patience;
  if (r.resume && cmd.count("--epochs") > 0) r.max_epochs = o.max_epochs;
  if (r.resume && cmd.count("--patience") > 0) r.patience = o.patience;
  if (o.epochs_now > 0) r.epochs_now = o.epochs_now;
  fmt::print(
      "{}: {} training and {} validation sequences (50 Hz, 10 phase offsets per episode), dataset hash {:016x}\n",
      data.source, data.training.size(), data.validation.size(), data.hash);
  r.progress = [&o](const nn_host::EpochRecord& e, const nn_host::TrainingState& s) {
    if (e.epoch % o.report_every == 0 || e.epoch == 1 || s.best_epoch == e.epoch) {
      fmt::print("epoch {:>5}  training {:.4e}  validation {:.4e}  best {:.4e} (epoch {})  {:.2f} s\n", e.epoch,
                 e.training_loss, e.validation_loss, s.best_validation_loss, s.best_epoch, e.seconds);
      std::fflush(stdout);
    }
  };
  const nn_host::RunResult result = nn_host::run_training(data, r);
  const nn_host::TrainingState& s = result.state;
  fmt::print("\n{} after {} epochs; best validation MSE {:.4e} at epoch {} (normalised units)\n",
             result.finished ? "finished" : "paused (resume with --resume)", s.epoch, s.best_validation_loss,
             s.best_epoch);
  fmt::print("model {} x {} written to {}\n", s.shape.layers, s.shape.units, result.model.string());
  fmt::print("loss curves: {}{}\n", (r.folder / "loss.csv").string(),
             result.plot_problem ? "; no PNG: " + *result.plot_problem : ", " + (r.folder / "loss.png").string());
  nn_host::LoadedModel model = nn_host::LoadedModel::from_file(result.model.string());
  print_leader_prediction(model, nn_host::whole_episodes(data.validation), "\nvalidation demonstrations");
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  nn_host::TrainConfig& c = o->run.config;
  o->max_epochs = c.max_epochs;
  o->patience = c.patience;
  CLI::App* cmd = app.add_subcommand("train", "Train the S2SM LSTM on demonstrations (BPTT, Adam, MSE)");
  o->source.add_options(*cmd);
  cmd->add_option("--out", o->run.folder, "folder for the checkpoint, loss curves and model")->required();
  cmd->add_flag("--resume", o->run.resume, "continue the run in --out from its checkpoint");
  cmd->add_option("--layers", c.layers, "LSTM layers (the paper: 8)")->check(CLI::Range(1, 8))->capture_default_str();
  cmd->add_option("--units", c.units, "units per layer, a multiple of 4 (the paper: 200)")
      ->check(CLI::Range(4, 256))
      ->check([](const std::string& v) { return std::stoul(v) % 4 == 0 ? "" : "must be a multiple of 4"; })
      ->capture_default_str();
  cmd->add_option("--batch", c.batch_size, "sequences per mini-batch")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--lr", c.learning_rate, "Adam learning rate")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--epochs", o->max_epochs, "stop after this many epochs in all")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--patience", o->patience, "stop after this many epochs without a better validation loss")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--epochs-now", o->epochs_now, "pause after this many epochs of this invocation (resumable)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--feedback", c.feedback,
                  "weight of the model's own follower prediction in its next input "
                  "(1: S2SM autoregression, 0: teacher forcing)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--feedback-warmup", c.feedback_warmup_epochs,
                  "epochs over which the feedback rises from 0 to --feedback")
      ->capture_default_str();
  cmd->add_option("--through-feedback", c.through_feedback,
                  "backpropagate through the fed-back predictions (false: treat them as given inputs)")
      ->capture_default_str();
  cmd->add_option("--input-noise", c.input_noise,
                  "standard deviation of white noise on the follower inputs in training (normalised units; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--position-noise", c.position_noise,
                  "standard deviation of an offset per sequence on the position commands x, y in training "
                  "(normalised units; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--offset-noise", c.offset_noise,
                  "standard deviation of an offset per sequence on each follower input in training "
                  "(normalised units; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--yaw-spread", c.yaw_spread_rad,
                  "turn each training sequence about the base by an angle drawn from [-this, this] rad each epoch, "
                  "its position command with it (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--clip", c.clip_norm, "gradient norm limit (0: off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", c.seed, "initialisation and shuffling seed")->capture_default_str();
  cmd->add_option("--threads", c.threads, "threads (results depend on the seed and this number only)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--report-every", o->report_every, "print every n-th epoch")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([o, cmd] { run(*o, *cmd); });
}

}  // namespace turner::cli

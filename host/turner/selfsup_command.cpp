#include "selfsup_command.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "progress.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/nn_host/byte_io.hpp"
#include "turner/selfsup/report.hpp"
#include "turner/selfsup/selfsup_run.hpp"

namespace turner::cli {
namespace {

struct Options {
  std::string out = "runs/selfsup";
  std::string preset = "embedded";
  bool quick = false;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string shard;
  std::string demos;
  std::uint64_t seed = 1;
  std::optional<double> input_noise, position_noise, offset_noise, yaw_spread;
  std::optional<std::size_t> fine_tune_epochs;
  std::optional<std::size_t> round2_epochs;
  std::optional<double> fine_tune_rate;
  std::optional<bool> equal_sequences;
  std::optional<bool> fine_tune_augmentation;
  bool report_only = false;
};

selfsup::Shard parse_shard(const std::string& text) {
  selfsup::Shard s;
  if (text.empty()) return s;
  std::size_t i = 0, n = 0;
  char slash = 0;
  if (std::sscanf(text.c_str(), "%zu%c%zu", &i, &slash, &n) != 3 || slash != '/' || n == 0 || i == 0 || i > n) {
    throw std::invalid_argument("--shard " + text + ": give i/N with 1 <= i <= N, e.g. 2/4");
  }
  s.index = i;
  s.count = n;
  return s;
}

void run(const Options& o) {
  selfsup::RunSettings s;
  s.folder = o.out;
  s.protocol = selfsup::preset(o.quick ? "quick" : o.preset);
  s.protocol.seed = o.seed;
  if (o.input_noise) s.protocol.input_noise = *o.input_noise;
  if (o.position_noise) s.protocol.position_noise = *o.position_noise;
  if (o.offset_noise) s.protocol.offset_noise = *o.offset_noise;
  if (o.yaw_spread) s.protocol.yaw_spread_rad = *o.yaw_spread;
  // An epoch count from the command line: patience half of it.
  const auto length = [](std::size_t epochs) {
    return selfsup::TrainingLength{epochs, std::max<std::size_t>(1, epochs / 2)};
  };
  if (o.fine_tune_epochs) s.protocol.fine_tune = s.protocol.round2_fine_tune = length(*o.fine_tune_epochs);
  if (o.round2_epochs) s.protocol.round2_fine_tune = length(*o.round2_epochs);
  if (o.fine_tune_rate) s.protocol.fine_tune_learning_rate = *o.fine_tune_rate;
  if (o.equal_sequences) s.protocol.equal_sequences = *o.equal_sequences;
  if (o.fine_tune_augmentation) s.protocol.fine_tune_position_augmentation = *o.fine_tune_augmentation;
  s.threads = o.threads;
  s.shard = parse_shard(o.shard);
  s.demos = o.demos;
  if (o.report_only) {
    fmt::print("report: {}\n", selfsup::write_report(s.folder, s.protocol).string());
    return;
  }
  const auto started = std::chrono::steady_clock::now();
  std::unique_ptr<Progress> bar;
  std::string stage;
  std::size_t total = 0;
  selfsup::RunEvents e;
  e.stage_begin = [&](const std::string& name, std::size_t n) {
    stage = name;
    total = n;
    bar.reset();
  };
  e.progress = [&](std::size_t done, std::size_t n) {
    if (n == 0) n = total;
    if (!bar) bar = std::make_unique<Progress>(stage, n);
    bar->update(done);
  };
  e.stage_end = [&] {
    if (bar) bar->finish();
    bar.reset();
  };
  e.note = [](const std::string& text) {
    fmt::print("{}\n", text);
    std::fflush(stdout);
  };
  fmt::print("turner selfsup: preset {}, S2SM {} x {}, {} threads, run folder {}{}\n", s.protocol.preset,
             s.protocol.layers, s.protocol.units, s.threads, s.folder.string(),
             s.shard.whole() ? "" : fmt::format(", shard {}/{}", s.shard.index, s.shard.count));
  const bool done = selfsup::run_selfsup(s, e);
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60.0;
  if (done) {
    fmt::print("done in {:.1f} min; report: {}\n", minutes, (s.folder / "report" / "report.md").string());
  } else {
    fmt::print(
        "shard part done in {:.1f} min: merge the shards' folders into each (turner selfsup-merge) and run the "
        "shards again; repeat until the run reports done\n",
        minutes);
  }
}

struct EvaluateOptions {
  std::string model;
  std::string out;
  std::string preset = "embedded";
  int trials = 0;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::uint64_t seed = 1;
};

// One model on the protocol's evaluation grid, as a stage of its own folder.
void evaluate(const EvaluateOptions& o) {
  const selfsup::Protocol p = selfsup::preset(o.preset);
  const std::vector<std::uint8_t> blob = nn_host::read_file(o.model);
  const auto view = nn::parse_model_blob(blob);
  if (!view) throw std::invalid_argument(o.model + " is not a model blob turner can read");
  selfsup::TrialBatch b;
  b.run_folder = o.out;
  b.stage = "evaluate";
  const int trials = o.trials > 0 ? o.trials : p.trials;
  for (const selfsup::Pattern& pattern : selfsup::grid(p.positions, p.times_s, p.pancakes())) {
    for (int a = 1; a <= trials; ++a) b.trials.push_back(selfsup::plan_trial(b.stage, pattern, a));
  }
  b.model = blob;
  b.path = view->scheme == nn::blob::Scheme::float32 ? sil::InferencePath::float32 : sil::InferencePath::fixed_point;
  b.run_seed = o.seed;
  b.threads = o.threads;
  b.keep_successes = false;
  Progress bar("evaluate", b.trials.size());
  const selfsup::StageResults r = selfsup::run_trials(b, [&](std::size_t done, std::size_t) { bar.update(done); });
  bar.finish();
  int successes = 0;
  double error = 0.0;
  int timed = 0;
  for (const auto& [id, t] : r.by_id) {
    successes += t.success ? 1 : 0;
    if (t.success && t.completion_time_s > 0) {
      error += t.completion_time_s - t.T_s;
      ++timed;
    }
  }
  fmt::print(
      "{}: {} of {} trials successful ({:.1f} %), mean t_f - T {:+.2f} s over {} timed successes; results in {}\n",
      o.model, successes, r.by_id.size(), 100.0 * successes / std::max<std::size_t>(1, r.by_id.size()),
      timed > 0 ? error / timed : 0.0, timed, selfsup::stage_folder(o.out, b.stage).string());
}

}  // namespace

void add_selfsup_commands(CLI::App& app) {
  auto e = std::make_shared<EvaluateOptions>();
  CLI::App* ev = app.add_subcommand("evaluate", "Evaluate one model blob on the paper's grid of autonomous SIL trials");
  ev->add_option("model", e->model, "model blob")->required()->check(CLI::ExistingFile);
  ev->add_option("--out", e->out, "folder for the results (resumable)")->required();
  ev->add_option("--preset", e->preset, "grid of this preset")
      ->check(CLI::IsMember({"embedded", "paper", "quick"}))
      ->capture_default_str();
  ev->add_option("--trials", e->trials, "trials per pattern (default: the preset's)")->check(CLI::PositiveNumber);
  ev->add_option("--threads", e->threads, "threads")->check(CLI::Range(1, 64))->capture_default_str();
  ev->add_option("--seed", e->seed, "placement seed")->capture_default_str();
  ev->callback([e] { evaluate(*e); });

  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("selfsup",
                                     "The self-supervised loop end to end: train, autonomous trials, "
                                     "collect successes, fine-tune, evaluate, report (resumable)");
  cmd->add_option("--out", o->out, "run folder (an interrupted run continues where it stopped)")->capture_default_str();
  cmd->add_option("--preset", o->preset, "embedded (2 x 128, the default), paper (8 x 200, long) or quick")
      ->check(CLI::IsMember({"embedded", "paper", "quick"}))
      ->capture_default_str();
  cmd->add_flag("--quick", o->quick, "a small grid and short training for a first look (= --preset quick)");
  cmd->add_option("--threads", o->threads,
                  "trial and training threads (results depend on the thread count only "
                  "through training)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--shard", o->shard, "i/N: run only every N-th trial of the next trial stage, then stop");
  cmd->add_option("--demos", o->demos, "demonstrations folder (default: <out>/demos, collected when missing)");
  cmd->add_option("--seed", o->seed, "seed of the demonstrations, placements and training")->capture_default_str();
  cmd->add_option("--input-noise", o->input_noise,
                  "training: white noise on the follower inputs, normalised units (default: the preset's; 0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--position-noise", o->position_noise,
                  "training: an offset per sequence on the position commands (default: the preset's; 0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--offset-noise", o->offset_noise,
                  "training: an offset per sequence on the follower inputs (default: the preset's; 0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--yaw-spread", o->yaw_spread,
                  "training: turn each sequence about the base by up to this angle, its command with it [rad] "
                  "(default: the preset's; 0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--fine-tune-epochs", o->fine_tune_epochs,
                  "epochs of every fine-tuning, round 2's included (default: the preset's; patience half of it)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--round2-epochs", o->round2_epochs,
                  "epochs of round 2's fine-tuning (default: the preset's, 12 for embedded; patience half of it)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--fine-tune-rate", o->fine_tune_rate,
                  "Adam's learning rate in each fine-tuning (default: the preset's)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--equal-sequences", o->equal_sequences,
                  "fine-tuning: every sequence's loss counts alike, whatever its length (true/false; default: the "
                  "preset's)");
  cmd->add_option("--fine-tune-augmentation", o->fine_tune_augmentation,
                  "fine-tuning: keep the position offset and the turn about the base (true/false; default: the "
                  "preset's, false)");
  cmd->add_flag("--report-only", o->report_only, "only rewrite the report from what the run folder holds");
  cmd->callback([o] { run(*o); });

  auto into = std::make_shared<std::string>();
  auto from = std::make_shared<std::vector<std::string>>();
  CLI::App* merge = app.add_subcommand("selfsup-merge", "Copy shards' trial results into one run folder");
  merge->add_option("--into", *into, "the run folder to continue")->required();
  merge->add_option("shards", *from, "run folders of the shards")->required()->check(CLI::ExistingDirectory);
  merge->callback([into, from] {
    for (const std::string& f : *from) {
      fmt::print("{}: {} result files merged\n", f, selfsup::merge_shard(*into, f));
    }
  });
}

}  // namespace turner::cli

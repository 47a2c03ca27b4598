#include "turner/selfsup/selfsup_run.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "turner/dataset/episode_file.hpp"
#include "turner/nn_host/byte_io.hpp"
#include "turner/nn_host/dataset_split.hpp"
#include "turner/nn_host/episode_sequences.hpp"
#include "turner/nn_host/float_export.hpp"
#include "turner/nn_host/loaded_model.hpp"
#include "turner/nn_host/quantiser.hpp"
#include "turner/nn_host/training_run.hpp"
#include "turner/selfsup/report.hpp"
#include "turner/sil/demonstration_set.hpp"

namespace turner::selfsup {
namespace {

// "name: A in the folder, B now" for each setting that differs ("absent" where one side lacks
// it): which option to give, without comparing two whole lists by eye.
std::string setting_differences(const nlohmann::json& folder, const nlohmann::json& now) {
  std::string out;
  auto value = [](const nlohmann::json& j, const std::string& key) {
    return j.contains(key) ? j[key].dump() : "absent";
  };
  std::vector<std::string> keys;
  for (const auto& [key, v] : folder.items()) keys.push_back(key);
  for (const auto& [key, v] : now.items()) {
    if (!folder.contains(key)) keys.push_back(key);
  }
  for (const std::string& key : keys) {
    const std::string a = value(folder, key), b = value(now, key);
    if (a == b) continue;
    out += (out.empty() ? "" : "; ") + key + ": " + a + " in the folder, " + b + " now";
  }
  return out;
}

namespace fs = std::filesystem;

// A shard has done its part; the run continues after the merge.
struct ShardPause {};

struct Model {
  std::string name;
  std::vector<std::uint8_t> fixed, floating;
};

class Run {
 public:
  Run(const RunSettings& s, const RunEvents& e) : s_(s), e_(e), p_(s.protocol) {}

  void go() {
    check_folder();
    const fs::path demos = demonstrations();
    const nn_host::DemonstrationSplit human = load_demos(demos, nn_host::TimeLabel::measured);
    const nn_host::DemonstrationSplit human_commanded = load_demos(demos, nn_host::TimeLabel::commanded);

    const Model original = train("original", human, nullptr, Training::original);
    const StageResults eval0 = evaluate("eval-original", original, p_.pancakes(), p_.trials);
    const std::vector<TrialRecord> round1 = collect("collect-round1", original, eval0, p_.pancakes());

    nn_host::DemonstrationSplit d1 = human;
    add_round(d1, round1, p_.training_share[0], nn_host::TimeLabel::measured);
    const Model m1 = train("round1", d1, &original, Training::fine_tune);
    const StageResults eval1 = evaluate("eval-round1", m1, p_.pancakes(), p_.trials);
    const std::vector<TrialRecord> round2 = collect("collect-round2", m1, eval1, p_.pancakes());

    nn_host::DemonstrationSplit d2 = d1;
    add_round(d2, round2, p_.training_share[1], nn_host::TimeLabel::measured);
    const Model m2 = train("round2", d2, &m1, Training::round2);
    evaluate("eval-round2", m2, p_.pancakes(), p_.trials);
    if (p_.float_comparison) evaluate("eval-round2-float", m2, p_.pancakes(), p_.trials, sil::InferencePath::float32);

    if (p_.ablation) {
      nn_host::DemonstrationSplit a1 = human_commanded;
      add_round(a1, round1, p_.training_share[0], nn_host::TimeLabel::commanded);
      const Model ablation = train("ablation1", a1, &original, Training::fine_tune);
      evaluate("eval-ablation1", ablation, p_.pancakes(), p_.trials);
    }

    if (p_.untrained_objects) {
      for (const sil::ObjectKind kind : {sil::ObjectKind::fried_egg, sil::ObjectKind::hamburger_steak}) {
        const std::string name(sil::object_name(kind));
        const std::vector<sil::ObjectSpec> object{sil::default_object(kind)};
        const StageResults before = evaluate("eval-" + name + "-before", m2, object, p_.untrained_trials);
        const std::vector<TrialRecord> own = collect("collect-" + name, m2, before, object);
        nn_host::DemonstrationSplit only;
        only.source = name + " autonomous";
        add_round(only, own, p_.training_share[0], nn_host::TimeLabel::measured);
        if (only.training.empty() || only.validation.empty()) {
          note(fmt::format("{}: too few successes to fine-tune on ({} training, {} validation)", name,
                           only.training.size(), only.validation.size()));
          continue;
        }
        const Model fine = train(name, only, &m2, Training::fine_tune);
        evaluate("eval-" + name + "-after", fine, object, p_.untrained_trials);
      }
    }
  }

 private:
  void note(const std::string& text) const {
    if (e_.note) e_.note(text);
  }
  void begin(const std::string& stage, std::size_t total) const {
    if (e_.stage_begin) e_.stage_begin(stage, total);
  }
  void end() const {
    if (e_.stage_end) e_.stage_end();
  }

  nlohmann::json protocol_json() const {
    nlohmann::json j = {{"preset", p_.preset},
                        {"layers", p_.layers},
                        {"units", p_.units},
                        {"batch", p_.batch},
                        {"trials", p_.trials},
                        {"successes", p_.successes},
                        {"max_attempts", p_.max_attempts},
                        {"seed", p_.seed},
                        {"positions", p_.positions.size()},
                        {"times_s", p_.times_s},
                        {"masses_kg", p_.masses_kg},
                        {"input_noise", p_.input_noise},
                        {"position_noise", p_.position_noise},
                        {"offset_noise", p_.offset_noise},
                        {"yaw_spread_rad", p_.yaw_spread_rad},
                        {"fine_tune_epochs", p_.fine_tune.max_epochs},
                        {"round2_fine_tune_epochs", p_.round2_fine_tune.max_epochs}};
    // Runs made before these settings fine-tuned at 1e-3 with the position augmentation:
    // written always, so that such a run is refused rather than continued with another method.
    j["fine_tune_learning_rate"] = p_.fine_tune_learning_rate;
    j["fine_tune_position_augmentation"] = p_.fine_tune_position_augmentation;
    // Added later with the earlier behaviour as its default: written only when set, so that
    // runs made before it still resume.
    if (p_.equal_sequences) j["equal_sequences"] = true;
    return j;
  }

  // A folder made by another format, or with other settings, is refused rather than mixed.
  void check_folder() {
    fs::create_directories(s_.folder);
    const fs::path file = s_.folder / "run.json";
    const nlohmann::json mine = {
        {"format", "turner-selfsup"}, {"format_version", kRunFormatVersion}, {"protocol", protocol_json()}};
    if (fs::exists(file)) {
      nlohmann::json theirs;
      try {
        std::ifstream in(file);
        theirs = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + " is not readable (" + e.what() +
                                 "): this folder is not a turner selfsup run; choose another --out");
      }
      if (theirs.value("format", "") != "turner-selfsup" || theirs.value("format_version", 0) != kRunFormatVersion) {
        throw std::runtime_error(fmt::format(
            "{} is a run of format {} version {}, this turner reads version {}: "
            "start a new run in another folder",
            file.string(), theirs.value("format", "?"), theirs.value("format_version", 0), kRunFormatVersion));
      }
      if (theirs["protocol"] != mine["protocol"]) {
        throw std::runtime_error(
            fmt::format("{} was made with other settings ({}): resume it with the same options, "
                        "or choose another --out",
                        file.string(), setting_differences(theirs["protocol"], mine["protocol"])));
      }
      return;
    }
    std::ofstream(file) << mine.dump(2) << '\n';
  }

  fs::path demonstrations() {
    if (!s_.demos.empty()) return s_.demos;
    const fs::path folder = s_.folder / "demos";
    const auto set = sil::paper_demonstration_set();
    const dataset::Manifest m = dataset::Manifest::load(folder);
    if (m.entries().size() >= set.size()) return folder;
    begin("demonstrations", set.size());
    sil::collect(set, folder, p_.seed, s_.threads, e_.progress, [this](const std::string& text) { note(text); });
    end();
    return folder;
  }

  nn_host::DemonstrationSplit load_demos(const fs::path& folder, nn_host::TimeLabel label) const {
    nn_host::SplitOptions o;
    o.label = label;
    o.include = [](const dataset::ManifestEntry& e) { return e.round == 0; };
    nn_host::LoadedSplit l = nn_host::load_split(folder, o);
    for (const auto& skipped : l.skipped) note(fmt::format("skipped demonstration {}: {}", skipped.id, skipped.reason));
    l.split.source = "demos";
    return std::move(l.split);
  }

  // Successful episodes of a round, each pattern's first `training` to training and the rest
  // to validation, labelled with the measured t_f (or the commanded T for the ablation). A
  // success whose t_f was not found (the object slid onto the tray without the press θ2's
  // torque shows) has no label of its own and is left out of both, so that the ablation
  // differs from the method by the labels alone.
  void add_round(nn_host::DemonstrationSplit& d, const std::vector<TrialRecord>& round, int training,
                 nn_host::TimeLabel label) const {
    std::map<std::string, int> taken;
    int without_time = 0;
    for (const TrialRecord& r : round) {
      if (r.completion_time_s <= 0.0) {
        ++without_time;
        continue;
      }
      dataset::Episode e;
      try {
        e = dataset::read_episode(s_.folder / r.episode);
        nn_host::check_episode(e);
      } catch (const std::exception& error) {
        note(fmt::format("skipped episode {} ({}): {}", r.id, r.episode, error.what()));
        continue;
      }
      e.id = r.id;
      e.command.completion_time_s = label == nn_host::TimeLabel::measured ? e.measured_completion_time_s : r.T_s;
      (taken[r.pattern]++ < training ? d.training : d.validation).push_back(std::move(e));
    }
    if (without_time > 0) note(fmt::format("{} successes without a measured t_f left out (no label)", without_time));
  }

  // from: the model a fine-tuning starts from (nullptr for the original model).
  Model train(const std::string& name, const nn_host::DemonstrationSplit& split, const Model* from, Training training) {
    const fs::path folder = s_.folder / "models" / name;
    Model m{name, {}, {}};
    const fs::path fixed = folder / "model-int8.tmb";
    if (fs::exists(fixed)) {
      m.fixed = nn_host::read_file(fixed.string());
      m.floating = nn_host::read_file((folder / nn_host::kFloatModelFile).string());
      return m;
    }
    nn_host::RunOptions o;
    o.folder = folder;
    o.config = p_.train_config(training, s_.threads);
    o.resume = fs::exists(folder / nn_host::kCheckpointFile);
    std::optional<nn_host::MinMax> keep;
    if (from != nullptr) {
      const auto view = nn::parse_model_blob(from->floating);
      o.initial = nn_host::import_float_parameters(*view);
      keep = nn_host::import_normalisation(*view);
    }
    nn_host::DemonstrationSplit named = split;
    named.source = name;
    const nn_host::TrainingData data = nn_host::prepare(named, keep ? &*keep : nullptr);
    note(fmt::format("model {}: {} training and {} validation episodes ({} and {} sequences){}", name,
                     split.training.size(), split.validation.size(), data.training.size(), data.validation.size(),
                     from != nullptr ? ", fine-tuned from " + from->name : ""));
    begin("train-" + name, o.config.max_epochs);
    o.progress = [this](const nn_host::EpochRecord& r, const nn_host::TrainingState&) {
      if (e_.progress) e_.progress(r.epoch, 0);
    };
    const nn_host::RunResult result = nn_host::run_training(data, o);
    end();
    note(fmt::format("model {}: best validation MSE {:.3e} at epoch {} of {}", name, result.state.best_validation_loss,
                     result.state.best_epoch, result.state.epoch));
    m.floating = nn_host::read_file(result.model.string());
    const auto view = nn::parse_model_blob(m.floating);
    m.fixed = nn_host::quantise(*view, name, data).blob;
    nn_host::write_file_atomically(fixed.string(), m.fixed);
    return m;
  }

  StageResults run_stage(const std::string& stage, const Model& model, std::vector<PlannedTrial> trials,
                         sil::InferencePath path) {
    const StageResults before = load_results(stage_folder(s_.folder, stage));
    for (const std::string& problem : before.problems)
      note("stage " + stage + ": skipped a damaged result line, " + problem);
    std::size_t missing = 0;
    for (const PlannedTrial& t : trials) missing += before.by_id.count(t.id) == 0 ? 1 : 0;
    if (missing == 0) return before;
    TrialBatch b;
    b.run_folder = s_.folder;
    b.stage = stage;
    b.trials = std::move(trials);
    b.model = path == sil::InferencePath::float32 ? model.floating : model.fixed;
    b.path = path;
    b.run_seed = p_.seed;
    b.threads = s_.threads;
    b.shard = s_.shard;
    // The figures' examples (Fig. 14): every time at the centre, first attempt.
    b.keep_always = [](const PlannedTrial& t) {
      return t.attempt == 1 && t.pattern.position == sil::GridPosition::center;
    };
    begin(stage, 0);
    StageResults after = run_trials(b, e_.progress);
    end();
    std::size_t still = 0;
    for (const PlannedTrial& t : b.trials) still += after.by_id.count(t.id) == 0 ? 1 : 0;
    if (still > 0) {
      note(fmt::format("stage {}: this shard's trials are done, {} trials of other shards are missing", stage, still));
      throw ShardPause{};
    }
    return after;
  }

  StageResults evaluate(const std::string& stage, const Model& model, const std::vector<sil::ObjectSpec>& objects,
                        int trials, sil::InferencePath path = sil::InferencePath::fixed_point) {
    std::vector<PlannedTrial> planned;
    for (const Pattern& p : grid(p_.positions, p_.times_s, objects)) {
      for (int a = 1; a <= trials; ++a) planned.push_back(plan_trial(stage, p, a));
    }
    return run_stage(stage, model, std::move(planned), path);
  }

  // Tops every pattern that succeeded at least once up to `successes` successes, in waves of
  // one more attempt each, so that which trials run depends on results alone, never on
  // threads or timing. The evaluation's own successes count.
  std::vector<TrialRecord> collect(const std::string& stage, const Model& model, const StageResults& evaluation,
                                   const std::vector<sil::ObjectSpec>& objects) {
    std::map<std::string, std::vector<TrialRecord>> found;
    for (const auto& [id, r] : evaluation.by_id) {
      if (r.success && !r.episode.empty()) found[r.pattern].push_back(r);
    }
    const std::vector<Pattern> patterns = grid(p_.positions, p_.times_s, objects);
    for (int attempt = p_.trials + 1; attempt <= p_.max_attempts; ++attempt) {
      std::vector<PlannedTrial> wave;
      for (const Pattern& p : patterns) {
        const auto& have = found[pattern_key(p)];
        if (!have.empty() && static_cast<int>(have.size()) < p_.successes)
          wave.push_back(plan_trial(stage, p, attempt));
      }
      if (wave.empty()) break;
      const StageResults r = run_stage(stage, model, wave, sil::InferencePath::fixed_point);
      for (const PlannedTrial& t : wave) {
        const TrialRecord& rec = r.by_id.at(t.id);
        if (rec.success && !rec.episode.empty()) found[rec.pattern].push_back(rec);
      }
    }
    std::vector<TrialRecord> out;
    std::size_t successful = 0;
    for (auto& [pattern, list] : found) {
      successful += list.empty() ? 0 : 1;
      std::sort(list.begin(), list.end(),
                [](const TrialRecord& a, const TrialRecord& b) { return a.attempt < b.attempt; });
      for (std::size_t i = 0; i < list.size() && static_cast<int>(i) < p_.successes; ++i) out.push_back(list[i]);
    }
    note(fmt::format("{}: {} successful episodes from the {} of {} patterns that succeeded at least once", stage,
                     out.size(), successful, patterns.size()));
    return out;
  }

  const RunSettings& s_;
  const RunEvents& e_;
  const Protocol& p_;
};

}  // namespace

bool run_selfsup(const RunSettings& settings, const RunEvents& events) {
  try {
    Run(settings, events).go();
  } catch (const ShardPause&) {
    return false;
  }
  write_report(settings.folder, settings.protocol);
  return true;
}

std::size_t merge_shard(const fs::path& into, const fs::path& from) {
  if (!fs::is_directory(from / "trials")) throw std::runtime_error(from.string() + " holds no trials/ to merge");
  std::size_t files = 0;
  for (const auto& stage : fs::directory_iterator(from / "trials")) {
    const fs::path target = into / "trials" / stage.path().filename();
    fs::create_directories(target / "episodes");
    for (const auto& f : fs::directory_iterator(stage.path())) {
      const std::string name = f.path().filename().string();
      if (name.starts_with("results-") && name.ends_with(".jsonl")) {
        fs::copy_file(f.path(), target / name, fs::copy_options::overwrite_existing);
        ++files;
      }
    }
    if (fs::is_directory(stage.path() / "episodes")) {
      for (const auto& f : fs::directory_iterator(stage.path() / "episodes")) {
        fs::copy_file(f.path(), target / "episodes" / f.path().filename(), fs::copy_options::skip_existing);
      }
    }
  }
  return files;
}

}  // namespace turner::selfsup

#include "turner/selfsup/trial_runner.hpp"

#include <fmt/format.h>

#include <map>
#include <memory>
#include <mutex>

#include "turner/dataset/episode_file.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/sil/demonstration_set.hpp"
#include "turner/wire/mode.hpp"

namespace turner::selfsup {

std::filesystem::path stage_folder(const std::filesystem::path& run_folder, const std::string& stage) {
  return run_folder / "trials" / stage;
}

StageResults run_trials(const TrialBatch& b, const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::filesystem::path folder = stage_folder(b.run_folder, b.stage);
  std::filesystem::create_directories(folder / "episodes");
  const StageResults before = load_results(folder);
  const auto view = nn::parse_model_blob(b.model);
  if (!view) throw std::invalid_argument("stage " + b.stage + ": the model blob does not parse");
  const nn::ModelDims dims = view->dims;
  std::vector<std::size_t> todo;
  std::size_t owned = 0;
  for (std::size_t i = 0; i < b.trials.size(); ++i) {
    if (!b.shard.owns(i)) continue;
    ++owned;
    if (before.by_id.count(b.trials[i].id) == 0) todo.push_back(i);
  }
  const std::string file =
      b.shard.whole() ? "results.jsonl" : fmt::format("results-{}of{}.jsonl", b.shard.index, b.shard.count);
  ResultWriter writer(folder / file);
  std::mutex mutex;
  std::size_t done = owned - todo.size();
  if (progress) progress(done, owned);
  // One device per session; sessions are per worker thread, so devices are too.
  struct Flashed {
    std::unique_ptr<sil::AutonomousDevice> device;
    bool flashed = false;
  };
  std::map<sil::SilSession*, Flashed> devices;
  sil::for_each_in_parallel(
      todo.size(), b.threads, true,
      [&](std::size_t k) -> const sil::ObjectSpec& { return b.trials[todo[k]].pattern.object; },
      [&](std::size_t k, sil::SilSession& session) {
        Flashed* slot = nullptr;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          slot = &devices[&session];
        }
        // Only this thread uses this session, so its device needs no lock.
        if (!slot->device) slot->device = std::make_unique<sil::AutonomousDevice>(session, b.path, dims);
        if (!slot->flashed) {
          slot->device->flash(b.model);
          slot->flashed = true;
        }
        sil::AutonomousDevice* device = slot->device.get();
        const PlannedTrial& t = b.trials[todo[k]];
        sil::AutonomousOutcome out = device->run(to_spec(t, b.run_seed));
        dataset::Episode& e = out.episode;
        TrialRecord r;
        r.id = t.id;
        r.pattern = pattern_key(t.pattern);
        r.position = std::string(sil::position_name(t.pattern.position));
        r.T_s = t.pattern.T_s;
        r.object = e.object;
        r.mass_kg = e.mass_kg;
        r.attempt = t.attempt;
        r.success = e.success;
        r.completion_time_s = e.measured_completion_time_s;
        r.on_tray = e.truth && e.truth->object_on_tray;
        r.object_end = out.object_end;
        r.end_mode = wire::mode_name(out.final_mode);
        r.safe_reason = out.final_mode == wire::Mode::safe ? wire::safe_reason_text(out.safe_reason) : "";
        if ((b.keep_successes && e.success) || (b.keep_always && b.keep_always(t))) {
          e.start_image = {};
          e.end_image = {};
          const std::string name = r.pattern + "-" + std::to_string(t.attempt) + ".h5";
          dataset::write_episode(e, folder / "episodes" / name);
          r.episode = (std::filesystem::path("trials") / b.stage / "episodes" / name).string();
        }
        writer.append(r);
        const std::lock_guard<std::mutex> lock(mutex);
        if (progress) progress(++done, owned);
      });
  return load_results(folder);
}

}  // namespace turner::selfsup

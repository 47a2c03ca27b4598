#include "turner/selfsup/trial_log.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace turner::selfsup {
namespace {

nlohmann::json to_json(const TrialRecord& r) {
  return {{"id", r.id},           {"pattern", r.pattern},      {"position", r.position},
          {"T_s", r.T_s},         {"object", r.object},        {"mass_kg", r.mass_kg},
          {"attempt", r.attempt}, {"success", r.success},      {"completion_time_s", r.completion_time_s},
          {"on_tray", r.on_tray}, {"end_mode", r.end_mode},    {"safe_reason", r.safe_reason},
          {"episode", r.episode}, {"object_end", r.object_end}};
}

TrialRecord from_json(const nlohmann::json& j) {
  TrialRecord r;
  r.id = j.at("id").get<std::string>();
  r.pattern = j.at("pattern").get<std::string>();
  r.position = j.at("position").get<std::string>();
  r.T_s = j.at("T_s").get<double>();
  r.object = j.at("object").get<std::string>();
  r.mass_kg = j.at("mass_kg").get<double>();
  r.attempt = j.at("attempt").get<int>();
  r.success = j.at("success").get<bool>();
  r.completion_time_s = j.at("completion_time_s").get<double>();
  r.on_tray = j.at("on_tray").get<bool>();
  r.end_mode = j.at("end_mode").get<std::string>();
  r.safe_reason = j.at("safe_reason").get<std::string>();
  r.episode = j.at("episode").get<std::string>();
  r.object_end = j.value("object_end", "");
  return r;
}

}  // namespace

StageResults load_results(const std::filesystem::path& stage_folder) {
  StageResults out;
  if (!std::filesystem::is_directory(stage_folder)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(stage_folder)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("results") && name.ends_with(".jsonl")) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    std::ifstream in(file);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (line.empty()) continue;
      try {
        TrialRecord r = from_json(nlohmann::json::parse(line));
        out.by_id[r.id] = std::move(r);
      } catch (const std::exception& e) {
        out.problems.push_back(file.string() + ":" + std::to_string(n) + ": " + e.what());
      }
    }
  }
  return out;
}

ResultWriter::ResultWriter(const std::filesystem::path& file) : file_(file) {
  std::filesystem::create_directories(file.parent_path());
  out_.open(file, std::ios::app);
  if (!out_) throw std::runtime_error("cannot append to " + file.string() + ": check the run folder is writable");
}

void ResultWriter::append(const TrialRecord& r) {
  const std::lock_guard<std::mutex> lock(mutex_);
  out_ << to_json(r).dump() << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + file_.string() + " failed (disk full?)");
}

}  // namespace turner::selfsup

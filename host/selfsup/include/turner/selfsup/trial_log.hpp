// The results of a stage's trials, one JSON object per line in <stage>/results*.jsonl,
// appended and flushed as each trial ends: an interrupted stage keeps every finished trial,
// and a shard writes its own file (results-<i>of<N>.jsonl) that a merge copies beside the
// others. A line that does not parse (a write cut off) is reported and its trial run again.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace turner::selfsup {

struct TrialRecord {
  std::string id;
  std::string pattern;
  std::string position;
  double T_s = 0.0;
  std::string object;
  double mass_kg = 0.0;
  int attempt = 0;
  bool success = false;             // the tray image's judgement
  double completion_time_s = -1.0;  // measured t_f; < 0 when none was found
  bool on_tray = false;             // the simulation's truth, for checking the judge
  std::string end_mode;             // the device's mode when the run ended
  std::string safe_reason;
  std::string episode;     // file relative to the run folder, "" when not kept
  std::string object_end;  // simulation only: tray, plate, turner, dropped
};

struct StageResults {
  std::map<std::string, TrialRecord> by_id;
  std::vector<std::string> problems;  // "file:line: what" for lines that were skipped
};

StageResults load_results(const std::filesystem::path& stage_folder);

class ResultWriter {
 public:
  // file: e.g. results.jsonl or results-1of4.jsonl inside the stage folder.
  explicit ResultWriter(const std::filesystem::path& file);
  void append(const TrialRecord& r);

 private:
  std::mutex mutex_;
  std::ofstream out_;
  std::filesystem::path file_;
};

}  // namespace turner::selfsup

#include "turner/nn_host/dataset_split.hpp"

#include <stdexcept>

#include "turner/dataset/episode_file.hpp"
#include "turner/dataset/manifest.hpp"
#include "turner/nn_host/episode_sequences.hpp"

namespace turner::nn_host {

LoadedSplit load_split(const std::filesystem::path& folder, const SplitOptions& options) {
  if (!std::filesystem::is_regular_file(folder / dataset::Manifest::kFileName)) {
    throw std::runtime_error(folder.string() + " holds no " + dataset::Manifest::kFileName +
                             ": give a folder made by `turner collect` or `turner selfsup`");
  }
  const dataset::Manifest manifest = dataset::Manifest::load(folder);
  LoadedSplit out;
  out.split.source = folder.string();
  for (const dataset::ManifestEntry& entry : manifest.entries()) {
    // Only successes teach the task; a failure is neither trained on nor validated against.
    if (!entry.success) continue;
    if (options.include && !options.include(entry)) continue;
    const std::filesystem::path file = folder / entry.file;
    dataset::Episode e;
    try {
      e = dataset::read_episode(file);
    } catch (const std::exception& error) {
      out.skipped.push_back({entry.id, error.what()});  // names the file
      continue;
    }
    try {
      check_episode(e);
    } catch (const std::exception& error) {
      out.skipped.push_back({entry.id, file.string() + ": " + error.what()});
      continue;
    }
    // Images are not model inputs; dropping them keeps a large dataset in memory.
    e.start_image = {};
    e.end_image = {};
    if (options.label == TimeLabel::measured && e.measured_completion_time_s > 0.0) {
      e.command.completion_time_s = e.measured_completion_time_s;
    } else {
      e.command.completion_time_s = entry.command_T_s;
    }
    (entry.split == dataset::Split::train ? out.split.training : out.split.validation).push_back(std::move(e));
  }
  if (out.split.training.empty() || out.split.validation.empty()) {
    std::string message = folder.string() + ": no successful " +
                          (out.split.training.empty() ? std::string("training") : std::string("validation")) +
                          " episode to use";
    if (out.skipped.empty()) {
      message += ": the manifest lists none; record more with `turner collect`";
    } else {
      message += "; " + std::to_string(out.skipped.size()) + " could not be read:";
      for (std::size_t k = 0; k < out.skipped.size(); ++k) {
        message += (k == 0 ? " " : "; ") + out.skipped[k].reason;
      }
      message += ". Copy or record them again (`turner collect` resumes), or drop them from " +
                 (folder / dataset::Manifest::kFileName).string();
    }
    throw std::runtime_error(message);
  }
  return out;
}

}  // namespace turner::nn_host

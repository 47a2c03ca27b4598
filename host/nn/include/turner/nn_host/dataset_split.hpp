// The training and validation demonstrations of a dataset folder (manifest.json and its
// episode files), as the paper's learning uses them (Sec. V-D): the successful episodes
// only, each in the split its manifest entry names, with the completion-time label chosen
// by the caller.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "turner/dataset/manifest.hpp"
#include "turner/nn_host/demonstrations.hpp"

namespace turner::nn_host {

enum class TimeLabel {
  measured,   // T in the model's input is the episode's measured t_f where one was found
  commanded,  // T stays the commanded completion time (the ablation of Sec. V-D's relabelling)
};

struct SplitOptions {
  TimeLabel label = TimeLabel::measured;
  // Entries to use (default: all); e.g. the human demonstrations and rounds up to n.
  std::function<bool(const dataset::ManifestEntry&)> include;
};

struct SkippedEpisode {
  std::string id;
  std::string reason;  // names the file and says why it could not be used
};

struct LoadedSplit {
  DemonstrationSplit split;
  std::vector<SkippedEpisode> skipped;  // unreadable files, reported, never used
};

// Throws std::runtime_error for a folder without a readable manifest, or when no
// successful episode is left for training or for validation (naming the episodes that could
// not be read, and why).
LoadedSplit load_split(const std::filesystem::path& folder, const SplitOptions& options = {});

}  // namespace turner::nn_host

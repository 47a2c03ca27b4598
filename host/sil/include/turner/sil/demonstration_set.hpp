// The paper's set of human demonstrations (Sec. V-A): 4 positions (lower left, upper left,
// lower right, upper right) × T ∈ {4, 8, 12} s × {30, 90} g × 2 trials = 48 episodes, one of
// each pair for training and the other for validation; and running many SIL trials at once.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "turner/dataset/episode.hpp"
#include "turner/dataset/manifest.hpp"
#include "turner/sil/demonstration.hpp"

namespace turner::sil {

struct DemonstrationCondition {
  GridPosition position;
  double commanded_T_s;
  ObjectSpec object;
  int trial;  // 1-based
  dataset::Split split;
};

std::vector<DemonstrationCondition> paper_demonstration_set();
std::string episode_id(const DemonstrationCondition& c);
// Each condition's seed is derived from the set's seed and the episode id alone, so that an
// episode is the same whichever thread, order or run produces it.
std::uint64_t episode_seed(std::uint64_t set_seed, const std::string& id);

DemonstrationSpec to_spec(const DemonstrationCondition& c, std::uint64_t set_seed);

// Runs fn(index, session) for every index on `threads` threads, each with its own SIL
// sessions (one per object), in any order. Exceptions from fn are rethrown after all stop.
void for_each_in_parallel(std::size_t count, int threads, bool with_cameras,
                          const std::function<const ObjectSpec&(std::size_t)>& object_of,
                          const std::function<void(std::size_t, SilSession&)>& fn);

// Records the demonstrations into folder (episodes/<id>.h5 and manifest.json), skipping
// those the manifest already lists with their file present: an interrupted collection picks
// up where it stopped. progress(done, total) is called as episodes finish; note(text) for each
// demonstration the device ended in SAFE, which is recorded as a failure (the manifest has no
// field for the reason, so the note names it).
void collect(const std::vector<DemonstrationCondition>& conditions, const std::filesystem::path& folder,
             std::uint64_t set_seed, int threads, const std::function<void(std::size_t, std::size_t)>& progress,
             const std::function<void(const std::string&)>& note);

}  // namespace turner::sil

// A dataset folder's index (manifest.json): every episode file with its split and labels,
// so that training and the self-supervised rounds can choose episodes without opening them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace turner::dataset {

enum class Split : int { train, validation };
const char* split_name(Split s);

struct ManifestEntry {
  std::string id;
  std::string file;  // relative to the dataset folder
  Split split = Split::train;
  std::string source;  // "demonstration" or "autonomous"
  std::string object;
  double mass_kg = 0.0;
  std::string position;  // grid position name, or "" for an arbitrary one
  double command_x_m = 0.0;
  double command_y_m = 0.0;
  double command_T_s = 0.0;
  bool success = false;
  double completion_time_s = -1.0;
  int round = 0;  // 0: human demonstrations; n: collected for self-supervised round n
};

class Manifest {
 public:
  static constexpr int kFormatVersion = 1;
  static constexpr const char* kFileName = "manifest.json";

  // An empty manifest when the folder has none; throws std::runtime_error for one that is
  // malformed or of another format version, naming the field.
  static Manifest load(const std::filesystem::path& folder);
  // Atomic: written beside and renamed over the old one.
  void save(const std::filesystem::path& folder) const;

  // Replaces an entry of the same id.
  void add(const ManifestEntry& entry);
  [[nodiscard]] const std::vector<ManifestEntry>& entries() const { return entries_; }

 private:
  std::vector<ManifestEntry> entries_;
};

}  // namespace turner::dataset

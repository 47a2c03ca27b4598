#include "turner/dataset/manifest.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace turner::dataset {

const char* split_name(Split s) { return s == Split::train ? "train" : "validation"; }

namespace {

template <typename T>
T field(const nlohmann::json& j, const char* name, std::size_t index) {
  if (!j.contains(name)) {
    throw std::runtime_error("manifest entry " + std::to_string(index) + " has no '" + name + "'");
  }
  try {
    return j.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error("manifest entry " + std::to_string(index) + ": '" + name + "' has the wrong type");
  }
}

}  // namespace

Manifest Manifest::load(const std::filesystem::path& folder) {
  const std::filesystem::path path = folder / kFileName;
  Manifest m;
  if (!std::filesystem::exists(path)) return m;
  std::ifstream in(path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + " is not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("format") || j["format"] != "turner-dataset") {
    throw std::runtime_error(path.string() + " is not a turner dataset manifest");
  }
  if (!j.contains("format_version") || !j["format_version"].is_number_integer() ||
      j["format_version"] != kFormatVersion) {
    throw std::runtime_error(path.string() + " has format_version " +
                             (j.contains("format_version") ? j["format_version"].dump() : std::string("(none)")) +
                             "; this turner reads version " + std::to_string(kFormatVersion));
  }
  if (!j.contains("episodes") || !j["episodes"].is_array()) {
    throw std::runtime_error(path.string() + " has no 'episodes' list");
  }
  try {
    std::size_t index = 0;
    for (const nlohmann::json& e : j["episodes"]) {
      ManifestEntry entry;
      entry.id = field<std::string>(e, "id", index);
      entry.file = field<std::string>(e, "file", index);
      const std::string split = field<std::string>(e, "split", index);
      if (split != "train" && split != "validation") {
        throw std::runtime_error("manifest entry " + entry.id + ": split must be train or validation, not '" + split +
                                 "'");
      }
      entry.split = split == "train" ? Split::train : Split::validation;
      entry.source = field<std::string>(e, "source", index);
      entry.object = field<std::string>(e, "object", index);
      entry.mass_kg = field<double>(e, "mass_kg", index);
      entry.position = field<std::string>(e, "position", index);
      entry.command_x_m = field<double>(e, "command_x_m", index);
      entry.command_y_m = field<double>(e, "command_y_m", index);
      entry.command_T_s = field<double>(e, "command_T_s", index);
      entry.success = field<bool>(e, "success", index);
      entry.completion_time_s = field<double>(e, "completion_time_s", index);
      entry.round = field<int>(e, "round", index);
      m.entries_.push_back(entry);
      ++index;
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  return m;
}

void Manifest::save(const std::filesystem::path& folder) const {
  // In id order, so that the same episodes make the same file whatever order they came in.
  std::vector<const ManifestEntry*> sorted;
  for (const ManifestEntry& e : entries_) sorted.push_back(&e);
  std::sort(sorted.begin(), sorted.end(), [](const ManifestEntry* a, const ManifestEntry* b) { return a->id < b->id; });
  nlohmann::json episodes = nlohmann::json::array();
  for (const ManifestEntry* entry : sorted) {
    const ManifestEntry& e = *entry;
    episodes.push_back({{"id", e.id},
                        {"file", e.file},
                        {"split", split_name(e.split)},
                        {"source", e.source},
                        {"object", e.object},
                        {"mass_kg", e.mass_kg},
                        {"position", e.position},
                        {"command_x_m", e.command_x_m},
                        {"command_y_m", e.command_y_m},
                        {"command_T_s", e.command_T_s},
                        {"success", e.success},
                        {"completion_time_s", e.completion_time_s},
                        {"round", e.round}});
  }
  const nlohmann::json j = {{"format", "turner-dataset"}, {"format_version", kFormatVersion}, {"episodes", episodes}};
  std::filesystem::create_directories(folder);
  const std::filesystem::path path = folder / kFileName;
  std::filesystem::path temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary);
    if (!out) throw std::runtime_error("cannot write " + temporary.string() + ": is the folder writable?");
    out << j.dump(1) << '\n';
    if (!out) throw std::runtime_error("cannot write " + temporary.string() + ": disk full?");
  }
  std::filesystem::rename(temporary, path);
}

void Manifest::add(const ManifestEntry& entry) {
  for (ManifestEntry& e : entries_) {
    if (e.id == entry.id) {
      e = entry;
      return;
    }
  }
  entries_.push_back(entry);
}

}  // namespace turner::dataset

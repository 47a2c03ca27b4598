#include "turner/sil/demonstration_set.hpp"

#include <fmt/format.h>

#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "turner/codec/crc32.hpp"
#include "turner/dataset/episode_file.hpp"

namespace turner::sil {

std::vector<DemonstrationCondition> paper_demonstration_set() {
  std::vector<DemonstrationCondition> set;
  for (const GridPosition p : kDemonstratedPositions) {
    for (const double T : {4.0, 8.0, 12.0}) {
      for (const double mass : {0.030, 0.090}) {
        for (const int trial : {1, 2}) {
          set.push_back({p, T, object_spec(ObjectKind::pancake, mass), trial,
                         trial == 1 ? dataset::Split::train : dataset::Split::validation});
        }
      }
    }
  }
  return set;
}

std::string episode_id(const DemonstrationCondition& c) {
  return fmt::format("demo-{}-T{:g}-{}{:.0f}g-{}", position_name(c.position), c.commanded_T_s,
                     c.object.kind == ObjectKind::pancake ? "" : std::string(object_name(c.object.kind)) + "-",
                     c.object.mass_kg * 1000.0, c.trial);
}

std::uint64_t episode_seed(std::uint64_t set_seed, const std::string& id) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(id.data());
  const std::uint32_t h = codec::crc32({bytes, id.size()});
  return set_seed * 0x9E3779B97F4A7C15ull ^ (static_cast<std::uint64_t>(h) << 1 | 1u);
}

DemonstrationSpec to_spec(const DemonstrationCondition& c, std::uint64_t set_seed) {
  DemonstrationSpec s;
  s.id = episode_id(c);
  s.object = c.object;
  s.position = grid_position(c.position);
  s.commanded_T_s = c.commanded_T_s;
  s.seed = episode_seed(set_seed, s.id);
  // The object lies where it was put down, turned any way.
  s.object_yaw_rad = static_cast<double>(s.seed % 6283) / 1000.0;
  return s;
}

void for_each_in_parallel(std::size_t count, int threads, bool with_cameras,
                          const std::function<const ObjectSpec&(std::size_t)>& object_of,
                          const std::function<void(std::size_t, SilSession&)>& fn) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    // One session per object: worlds differ by object, and building one takes a moment.
    std::map<std::pair<int, double>, std::unique_ptr<SilSession>> sessions;
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        const ObjectSpec& object = object_of(i);
        auto& session = sessions[{static_cast<int>(object.kind), object.mass_kg}];
        if (!session) session = std::make_unique<SilSession>(object, with_cameras);
        fn(i, *session);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = count;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

void collect(const std::vector<DemonstrationCondition>& conditions, const std::filesystem::path& folder,
             std::uint64_t set_seed, int threads, const std::function<void(std::size_t, std::size_t)>& progress,
             const std::function<void(const std::string&)>& note) {
  std::filesystem::create_directories(folder / "episodes");
  dataset::Manifest manifest = dataset::Manifest::load(folder);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < conditions.size(); ++i) {
    const std::string id = episode_id(conditions[i]);
    bool done = false;
    for (const auto& e : manifest.entries()) {
      done = done || (e.id == id && std::filesystem::exists(folder / e.file));
    }
    if (!done) todo.push_back(i);
  }
  std::mutex manifest_mutex;
  std::size_t finished = conditions.size() - todo.size();
  if (progress) progress(finished, conditions.size());
  for_each_in_parallel(
      todo.size(), threads, true, [&](std::size_t k) -> const ObjectSpec& { return conditions[todo[k]].object; },
      [&](std::size_t k, SilSession& session) {
        const DemonstrationCondition& c = conditions[todo[k]];
        const DemonstrationSpec spec = to_spec(c, set_seed);
        const DemonstrationOutcome out = session.demonstrate(spec);
        const dataset::Episode& e = out.episode;
        const std::string file = "episodes/" + e.id + ".h5";
        dataset::write_episode(e, folder / file);
        const std::lock_guard<std::mutex> lock(manifest_mutex);
        manifest.add({e.id, file, c.split, "demonstration", e.object, e.mass_kg, std::string(position_name(c.position)),
                      e.command.x_m, e.command.y_m, e.command.completion_time_s, e.success,
                      e.measured_completion_time_s, 0});
        // Saved after every episode: an interruption loses at most the episodes in flight.
        manifest.save(folder);
        if (out.final_mode == wire::Mode::safe && note) {
          note(fmt::format("{}: the device entered SAFE ({}) at {:.3f} s; recorded as a failure", e.id,
                           wire::safe_reason_text(out.safe_reason),
                           static_cast<double>(e.follower.size()) / e.rate_hz));
        }
        ++finished;
        if (progress) progress(finished, conditions.size());
      });
}

}  // namespace turner::sil

#include "sil_commands.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "episode_plots.hpp"
#include "progress.hpp"
#include "turner/dataset/episode_file.hpp"
#include "turner/sil/demonstration_set.hpp"
#include "turner/sil/survey.hpp"

namespace turner::cli {
namespace {

int default_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

struct CollectOptions {
  std::string out;
  std::uint64_t seed = 1;
  int threads = default_threads();
};

void collect(const CollectOptions& o) {
  const auto set = sil::paper_demonstration_set();
  Progress bar("demonstrations", set.size());
  std::vector<std::string> notes;
  sil::collect(
      set, o.out, o.seed, o.threads, [&](std::size_t done, std::size_t) { bar.update(done); },
      [&](const std::string& text) { notes.push_back(text); });
  bar.finish();
  for (const std::string& text : notes) fmt::print(stderr, "{}\n", text);
  const dataset::Manifest manifest = dataset::Manifest::load(o.out);
  int successes = 0;
  double worst_time_error = 0.0;
  double sum_signed_error = 0.0;
  double sum_squared_error = 0.0;
  int timed = 0;
  // t_f against the simulation's contacts: the object's first with the tray (the put itself)
  // and the turner's (what θ2's reaction torque feels).
  double worst_truth_error = 0.0, sum_truth_error = 0.0;
  double worst_turner_error = 0.0, sum_turner_error = 0.0;
  int against_turner = 0;
  int within_20ms = 0;
  int against_truth = 0;
  for (const auto& entry : manifest.entries()) {
    successes += entry.success ? 1 : 0;
    if (!entry.success || entry.completion_time_s < 0.0) continue;
    // Against the command (the paper's human figures) and against the simulation's contact.
    const double error = entry.completion_time_s - entry.command_T_s;
    sum_signed_error += error;
    sum_squared_error += error * error;
    worst_time_error = std::max(worst_time_error, std::abs(error));
    ++timed;
    const dataset::Episode e = dataset::read_episode(std::filesystem::path(o.out) / entry.file);
    if (e.truth && e.truth->object_tray_contact_s >= 0.0) {
      const double truth_error = std::abs(entry.completion_time_s - e.truth->object_tray_contact_s);
      worst_truth_error = std::max(worst_truth_error, truth_error);
      sum_truth_error += truth_error;
      within_20ms += truth_error <= 0.020 ? 1 : 0;
      ++against_truth;
    }
    if (e.truth && e.truth->turner_tray_contact_s >= 0.0) {
      const double turner_error = std::abs(entry.completion_time_s - e.truth->turner_tray_contact_s);
      worst_turner_error = std::max(worst_turner_error, turner_error);
      sum_turner_error += turner_error;
      ++against_turner;
    }
  }
  fmt::print("{} demonstrations in {} ({} successful), manifest {}/{}\n", manifest.entries().size(), o.out, successes,
             o.out, dataset::Manifest::kFileName);
  if (timed > 0) {
    const double mean = sum_signed_error / timed;
    fmt::print(
        "t_f − T over the successful ones: mean {:.3f} s, variance {:.3f} s² (the paper's operators: 0.17 s, 0.46)\n",
        mean, sum_squared_error / timed - mean * mean);
    fmt::print(
        "t_f against the first object–tray contact in the simulation: mean |error| {:.1f} ms, max {:.1f} ms, {} of {} "
        "within 20 ms\n",
        against_truth ? 1000.0 * sum_truth_error / against_truth : 0.0, 1000.0 * worst_truth_error, within_20ms,
        against_truth);
    fmt::print("t_f against the turner's first tray contact: mean |error| {:.1f} ms, max {:.1f} ms\n",
               against_turner ? 1000.0 * sum_turner_error / against_turner : 0.0, 1000.0 * worst_turner_error);
  }
}

struct SurveyCommandOptions {
  std::vector<std::string> positions = {"all"};
  std::vector<double> times = {3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  std::vector<double> masses_g = {30};
  int trials = 1;
  std::uint64_t seed = 1;
  int threads = default_threads();
  double replay_from = 0.0;
};

void survey(const SurveyCommandOptions& o) {
  sil::SurveyOptions s;
  for (const std::string& name : o.positions) {
    if (name == "all") {
      s.positions.assign(sil::kAllPositions.begin(), sil::kAllPositions.end());
    } else if (const auto p = sil::parse_position(name)) {
      s.positions.push_back(*p);
    } else {
      throw std::invalid_argument("unknown position '" + name +
                                  "': use all, lower_left, upper_left, lower_right, upper_right, center, left, lower, "
                                  "right or upper");
    }
  }
  for (const double T : o.times) {
    if (!(T >= sil::TaskPlan::kMinPutTime_s && T <= sil::TaskPlan::kMaxPutTime_s)) {
      throw std::invalid_argument(fmt::format("completion time {} s is outside what the plan supports ({} to {} s)", T,
                                              sil::TaskPlan::kMinPutTime_s, sil::TaskPlan::kMaxPutTime_s));
    }
  }
  s.times_s = o.times;
  for (const double g : o.masses_g) s.masses_kg.push_back(g / 1000.0);
  s.trials = o.trials;
  s.seed = o.seed;
  s.threads = o.threads;
  if (o.replay_from > 0.0) s.replay_from_T_s = o.replay_from;
  const std::size_t total =
      s.positions.size() * s.times_s.size() * s.masses_kg.size() * static_cast<std::size_t>(s.trials);
  Progress bar(s.replay_from_T_s ? "replays" : "trials", total);
  const auto trials = sil::survey(s, [&](std::size_t done, std::size_t) { bar.update(done); });
  bar.finish();

  if (s.replay_from_T_s)
    fmt::print("Leader paths of T = {:g} s demonstrations, replayed time-compressed.\n", o.replay_from);
  fmt::print("success by the tray image (trials: {}):\n  T [s] ", s.trials * static_cast<int>(s.masses_kg.size()));
  for (const auto p : s.positions) fmt::print("{:>12}", sil::position_name(p));
  fmt::print("\n");
  std::map<std::pair<int, double>, std::pair<int, int>> cells;
  int successes = 0, disagreements = 0;
  double worst_time_error = 0.0, sum_time_error = 0.0, worst_position_error = 0.0;
  int timed = 0;
  std::map<std::string, int> failure_ends, safe_ends;
  for (const auto& t : trials) {
    auto& cell = cells[{static_cast<int>(t.position), t.commanded_T_s}];
    cell.second++;
    if (t.success_vision) {
      cell.first++;
      successes++;
      if (t.completion_time_s >= 0.0 && t.tray_contact_s >= 0.0) {
        const double signed_error = t.completion_time_s - t.tray_contact_s;
        const double e = std::abs(signed_error);
        // Item of the world's fidelity: each success's t_f within 20 ms of the true contact.
        if (e > 0.020) {
          fmt::print(
              "  t_f {:+.0f} ms from the first tray contact: {} T={:g} s {:.0f} g trial {} (t_f {:.3f} s, contact "
              "{:.3f} s)\n",
              1000.0 * signed_error, sil::position_name(t.position), t.commanded_T_s, t.mass_kg * 1000.0, t.trial,
              t.completion_time_s, t.tray_contact_s);
        }
        worst_time_error = std::max(worst_time_error, e);
        sum_time_error += e;
        timed++;
      }
    } else {
      failure_ends[t.object_end]++;
      const bool safe = t.end_mode == wire::Mode::safe;
      if (safe) safe_ends[wire::safe_reason_text(t.safe_reason)]++;
      fmt::print("  failed: {} T={:g} s {:.0f} g trial {}: {}the object ended: {}\n", sil::position_name(t.position),
                 t.commanded_T_s, t.mass_kg * 1000.0, t.trial,
                 safe ? fmt::format("the device entered SAFE ({}); ", wire::safe_reason_text(t.safe_reason)) : "",
                 t.object_end);
    }
    // A demonstration the device stopped is a failure whatever the tray shows: not the judge's.
    if (t.end_mode == wire::Mode::teleop && t.success_vision != t.success_truth) {
      ++disagreements;
      fmt::print("  disagreement: {} T={:g} s {:.0f} g trial {}: the tray image says {}, the simulation {}\n",
                 sil::position_name(t.position), t.commanded_T_s, t.mass_kg * 1000.0, t.trial,
                 t.success_vision ? "success" : "failure",
                 t.success_truth ? "resting on the tray" : "not resting on the tray");
    }
    worst_position_error = std::max(worst_position_error, t.position_error_m);
  }
  for (const double T : s.times_s) {
    fmt::print("  {:5.1f} ", T);
    for (const auto p : s.positions) {
      const auto& c = cells[{static_cast<int>(p), T}];
      fmt::print("{:>12}", fmt::format("{}/{}", c.first, c.second));
    }
    fmt::print("\n");
  }
  fmt::print("overall {}/{} = {:.1f} %\n", successes, trials.size(),
             100.0 * successes / static_cast<double>(trials.size()));
  if (!failure_ends.empty()) {
    std::string ends;
    for (const auto& [end, n] : failure_ends) ends += fmt::format("{}{} {}", ends.empty() ? "" : ", ", end, n);
    fmt::print("failures by where the object ended (simulation): {}\n", ends);
  }
  int safe_trials = 0;
  if (!safe_ends.empty()) {
    std::string reasons;
    for (const auto& [reason, n] : safe_ends) {
      reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", reason, n);
      safe_trials += n;
    }
    fmt::print("failures the device ended in SAFE: {} ({})\n", safe_trials, reasons);
  }
  fmt::print("vision judge vs simulation (object resting on the tray): {} disagreements in {} trials{}\n",
             disagreements, trials.size() - static_cast<std::size_t>(safe_trials),
             safe_trials > 0 ? " (those the device ended in SAFE left out)" : "");
  if (timed > 0) {
    fmt::print(
        "completion time t_f vs first object-tray contact, successful trials: mean |error| {:.1f} ms, max {:.1f} ms\n",
        1000.0 * sum_time_error / timed, 1000.0 * worst_time_error);
  }
  fmt::print("position from the start image vs true position: max error {:.2f} mm\n", 1000.0 * worst_position_error);
}

void show(const std::string& path, const std::string& out) {
  const dataset::Episode e = dataset::read_episode(path);
  fmt::print("episode {} ({}), {} {:.0f} g\n", e.id,
             e.source == dataset::EpisodeSource::demonstration ? "demonstration" : "autonomous", e.object,
             e.mass_kg * 1000.0);
  fmt::print("  command: x = {:.4f} m, y = {:.4f} m, T = {:.2f} s\n", e.command.x_m, e.command.y_m,
             e.command.completion_time_s);
  fmt::print("  {} samples at {:.0f} Hz ({:.2f} s), seed {}\n", e.leader.size(), e.rate_hz,
             static_cast<double>(e.leader.size()) / e.rate_hz, e.seed);
  fmt::print("  success (tray image): {}; completion time t_f: {}\n", e.success ? "yes" : "no",
             e.measured_completion_time_s >= 0.0 ? fmt::format("{:.3f} s", e.measured_completion_time_s) : "not found");
  if (e.truth) {
    const auto when = [](double t_s) { return t_s >= 0.0 ? fmt::format("{:.3f} s", t_s) : std::string("none"); };
    fmt::print(
        "  simulation: object at ({:.4f}, {:.4f}) m, first tray contact {} (the turner's {}), resting on the tray: "
        "{}\n",
        e.truth->x_m, e.truth->y_m, when(e.truth->object_tray_contact_s), when(e.truth->turner_tray_contact_s),
        e.truth->object_on_tray ? "yes" : "no");
  }
  const std::filesystem::path folder =
      out.empty() ? std::filesystem::path(path).parent_path() : std::filesystem::path(out);
  for (const auto& written : write_episode_plots(e, folder)) fmt::print("  wrote {}\n", written.string());
}

}  // namespace

void add_sil_commands(CLI::App& app) {
  auto collect_options = std::make_shared<CollectOptions>();
  CLI::App* c = app.add_subcommand("collect", "Record the paper's 48 demonstrations in the SIL world (resumable)");
  c->add_option("--out", collect_options->out, "dataset folder (episodes/ and manifest.json go there)")->required();
  c->add_option("--seed", collect_options->seed, "the demonstrations' seed")->capture_default_str();
  c->add_option("--threads", collect_options->threads, "trials run at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  c->callback([collect_options] { collect(*collect_options); });

  auto survey_options = std::make_shared<SurveyCommandOptions>();
  CLI::App* s =
      app.add_subcommand("survey", "Run the SIL operator over positions and completion times and report success");
  s->add_option("--positions", survey_options->positions, "grid positions, or all")->capture_default_str();
  s->add_option("--times", survey_options->times, "commanded completion times [s]")->capture_default_str();
  s->add_option("--masses", survey_options->masses_g, "pancake masses [g]")->capture_default_str();
  s->add_option("--trials", survey_options->trials, "trials per condition")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  s->add_option("--seed", survey_options->seed, "seed")->capture_default_str();
  s->add_option("--threads", survey_options->threads, "trials run at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  s->add_option("--replay-from", survey_options->replay_from,
                "replay the leader path of a demonstration made at this T, time-compressed to each --times value")
      ->check(CLI::Range(3.0, 16.0));
  s->callback([survey_options] { survey(*survey_options); });

  auto show_path = std::make_shared<std::string>();
  auto show_out = std::make_shared<std::string>();
  CLI::App* w = app.add_subcommand("show", "Summarise an episode and plot its joint traces and t_f");
  w->add_option("episode", *show_path, "episode file (.h5)")->required();
  w->add_option("--out", *show_out, "folder for the plots (default: the episode's)");
  w->callback([show_path, show_out] { show(*show_path, *show_out); });
}

}  // namespace turner::cli

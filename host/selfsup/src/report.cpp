#include "turner/selfsup/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "turner/dataset/episode_file.hpp"
#include "turner/selfsup/grid.hpp"
#include "turner/selfsup/trial_log.hpp"
#include "turner/selfsup/trial_runner.hpp"
#include "turner/sil/object_end.hpp"

namespace turner::selfsup {
namespace {

namespace fs = std::filesystem;

struct Count {
  int trials = 0;
  int successes = 0;
  void add(bool s) {
    ++trials;
    successes += s ? 1 : 0;
  }
  [[nodiscard]] double percent() const { return trials == 0 ? 0.0 : 100.0 * successes / trials; }
};

struct Timing {
  std::vector<double> errors;  // t_f − T of successful trials
  [[nodiscard]] double mean() const {
    double s = 0;
    for (double e : errors) s += e;
    return errors.empty() ? 0.0 : s / static_cast<double>(errors.size());
  }
  [[nodiscard]] double variance() const {
    if (errors.size() < 2) return 0.0;
    const double m = mean();
    double s = 0;
    for (double e : errors) s += (e - m) * (e - m);
    return s / static_cast<double>(errors.size() - 1);
  }
  [[nodiscard]] double mean_abs() const {
    double s = 0;
    for (double e : errors) s += std::abs(e);
    return errors.empty() ? 0.0 : s / static_cast<double>(errors.size());
  }
};

struct StageSummary {
  std::string stage;
  StageResults results;
  Count all, demonstrated, unlearned;
  std::map<std::string, Count> by_object;                               // "30g", "90g", "fried_egg"
  std::map<std::tuple<std::string, std::string, double>, Count> cells;  // object, position, T
  std::map<double, Timing> by_T;
  Timing timing;
  std::map<std::string, int> failures;  // how the failed trials ended
  int judge_disagreements = 0;
};

std::string object_label(const TrialRecord& r) {
  return r.object == "pancake" ? fmt::format("{:.0f}g", r.mass_kg * 1000.0) : r.object;
}

// A position and time of the human demonstrations (Sec. V-A).
bool demonstrated_cell(const std::string& position, double T_s) {
  const auto p = sil::parse_position(position);
  return p && is_demonstrated({*p, T_s, sil::default_object(sil::ObjectKind::pancake)});
}

bool demonstrated(const TrialRecord& r) { return r.object == "pancake" && demonstrated_cell(r.position, r.T_s); }

std::optional<StageSummary> summarise(const fs::path& run, const std::string& stage) {
  StageSummary s;
  s.stage = stage;
  s.results = load_results(stage_folder(run, stage));
  if (s.results.by_id.empty()) return std::nullopt;
  for (const auto& [id, r] : s.results.by_id) {
    s.all.add(r.success);
    (demonstrated(r) ? s.demonstrated : s.unlearned).add(r.success);
    s.by_object[object_label(r)].add(r.success);
    s.cells[{object_label(r), r.position, r.T_s}].add(r.success);
    // The simulation's view: the object lies on the tray (touching the blade or not).
    const bool on_tray = r.object_end.empty() ? r.on_tray : r.object_end == "tray";
    if (r.success != on_tray) ++s.judge_disagreements;
    if (r.success && r.completion_time_s > 0) {
      s.timing.errors.push_back(r.completion_time_s - r.T_s);
      s.by_T[r.T_s].errors.push_back(r.completion_time_s - r.T_s);
    }
    if (!r.success) {
      std::string how = r.end_mode == "safe"      ? "SAFE (" + r.safe_reason + ")"
                        : r.completion_time_s < 0 ? "no press on the tray"
                                                  : "pressed on the tray";
      if (const auto end = sil::describe_object_end(r.object_end)) how += fmt::format(", {}", *end);
      ++s.failures[how];
    }
  }
  return s;
}

// gnuplot from a script; returns why it failed, or nothing.
std::optional<std::string> plot(const std::string& script) {
  FILE* const g = popen("gnuplot 2>/dev/null", "w");
  if (g == nullptr) return "gnuplot could not be started (apt-get install gnuplot-nox)";
  std::fputs(script.c_str(), g);
  if (pclose(g) != 0) return "gnuplot failed";
  return std::nullopt;
}

const std::vector<std::string> kPositionRows[3] = {
    {"upper_left", "upper", "upper_right"}, {"left", "center", "right"}, {"lower_left", "lower", "lower_right"}};

// Table III–V: rows are positions, columns commanded times; * marks the demonstrated cells.
void success_table(std::ostream& md, const StageSummary& s, const std::string& object,
                   const std::vector<double>& times) {
  md << "| position |";
  for (double T : times) md << fmt::format(" {:g} s |", T);
  md << " all |\n|---|";
  for (std::size_t i = 0; i <= times.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& row : kPositionRows) {
    for (const std::string& position : row) {
      Count line;
      std::ostringstream cells;
      bool any = false;
      for (double T : times) {
        Count c;
        for (const auto& [key, count] : s.cells) {
          const auto& [o, p, t] = key;
          if ((object.empty() || o == object) && p == position && t == T) {
            c.trials += count.trials;
            c.successes += count.successes;
          }
        }
        any = any || c.trials > 0;
        line.trials += c.trials;
        line.successes += c.successes;
        const bool learned = (object.empty() || object == "30g" || object == "90g") && demonstrated_cell(position, T);
        cells << (c.trials == 0 ? " – |" : fmt::format(" {}{}/{} |", learned ? "*" : "", c.successes, c.trials));
      }
      if (!any) continue;
      md << "| " << position << " |" << cells.str() << fmt::format(" {:.1f} % |\n", line.percent());
    }
  }
  md << "\n";
}

std::string load_episode_velocities(const fs::path& file, std::size_t joint_index, const std::string& dat) {
  const dataset::Episode e = dataset::read_episode(file);
  std::ofstream out(dat);
  for (std::size_t k = 0; k < e.follower.size(); k += 5) {
    out << static_cast<double>(k) / e.rate_hz << ' ' << e.follower[k].omega[joint_index] << '\n';
  }
  return dat;
}

}  // namespace

fs::path write_report(const fs::path& run, const Protocol& p) {
  const fs::path folder = run / "report";
  fs::create_directories(folder);
  const std::vector<std::pair<std::string, std::string>> models = {
      {"eval-original", "original model"},
      {"eval-round1", "self-supervised model 1"},
      {"eval-round2", "self-supervised model 2"},
      {"eval-round2-float", "model 2, float32 inference"},
      {"eval-ablation1", "ablation: model 1 with commanded-T labels"}};
  std::map<std::string, StageSummary> s;
  for (const auto& [stage, name] : models) {
    if (auto x = summarise(run, stage)) s.emplace(stage, std::move(*x));
  }
  for (const char* o : {"fried_egg", "hamburger_steak"}) {
    for (const char* when : {"before", "after"}) {
      const std::string stage = fmt::format("eval-{}-{}", o, when);
      if (auto x = summarise(run, stage)) s.emplace(stage, std::move(*x));
    }
  }
  std::ofstream md(folder / "report.md");
  md << "# Self-supervised learning of variable-speed scooping and carrying: SIL run\n\n";
  md << fmt::format(
      "Run folder `{}`, preset `{}`: S2SM LSTM {} × {}, the quantized (int8/int16) model the device "
      "runs, through the firmware's AUTONOMOUS mode in the SIL world. Grid: {} positions × {} times × "
      "{} masses × {} trials per model. Collection: each pattern that succeeded at least once is topped "
      "up to {} successes (at most {} attempts, evaluation trials included). Seed {}.\n\n",
      run.string(), p.preset, p.layers, p.units, p.positions.size(), p.times_s.size(), p.masses_kg.size(), p.trials,
      p.successes, p.max_attempts, p.seed);

  md << "## Outcome against the paper\n\n";
  md << "| model | success | demonstrated cells | unlearned cells | mean t_f − T [s] | variance [s²] | mean abs. "
        "error [s] | paper success | paper mean error [s] |\n|---|---|---|---|---|---|---|---|---|\n";
  const std::map<std::string, std::pair<std::string, std::string>> paper = {
      {"eval-original", {"40.2 %", "0.65"}},
      {"eval-round1", {"81.6 %", "0.20"}},
      {"eval-round2", {"85.7 %", "0.01 (var. 0.43)"}}};
  for (const auto& [stage, name] : models) {
    if (!s.count(stage)) {
      md << fmt::format("| {} | not run | | | | | | | |\n", name);
      continue;
    }
    const StageSummary& x = s.at(stage);
    const auto pp = paper.count(stage) ? paper.at(stage) : std::pair<std::string, std::string>{"–", "–"};
    md << fmt::format("| {} | {:.1f} % ({}/{}) | {:.1f} % | {:.1f} % | {:+.2f} | {:.2f} | {:.2f} | {} | {} |\n", name,
                      x.all.percent(), x.all.successes, x.all.trials, x.demonstrated.percent(), x.unlearned.percent(),
                      x.timing.mean(), x.timing.variance(), x.timing.mean_abs(), pp.first, pp.second);
  }
  md << "\nThe human demonstrations (`turner collect`) for comparison: see the run's `demos/`; the paper's humans "
        "had a mean error of 0.17 s and a variance of 0.46 s².\n\n";

  if (s.count("eval-round2") && s.count("eval-round2-float")) {
    const double a = s.at("eval-round2").all.percent(), b = s.at("eval-round2-float").all.percent();
    md << fmt::format(
        "**Fixed point vs float (model 2, same grid and placements):** {:.1f} % vs {:.1f} %, a difference "
        "of {:.1f} points.\n\n",
        a, b, a - b);
  }
  if (s.count("eval-round1") && s.count("eval-ablation1")) {
    const StageSummary& r = s.at("eval-round1");
    const StageSummary& a = s.at("eval-ablation1");
    md << fmt::format(
        "**Labelling ablation (round 1's data, labels = commanded T instead of measured t_f):** success "
        "{:.1f} % vs {:.1f} % with measured labels; mean t_f − T {:+.2f} s (variance {:.2f}) vs {:+.2f} s "
        "(variance {:.2f}).\n\n",
        a.all.percent(), r.all.percent(), a.timing.mean(), a.timing.variance(), r.timing.mean(), r.timing.variance());
  }

  md << "## Success tables (like Tables III–V)\n\nCells: successes/trials; `*` marks the demonstrated positions and "
        "times.\n\n";
  for (const auto& [stage, name] : models) {
    if (!s.count(stage)) continue;
    md << "### " << name << "\n\n";
    for (const double m : p.masses_kg) {
      const std::string o = fmt::format("{:.0f}g", m * 1000.0);
      md << fmt::format("**{} pancake** ({:.1f} %)\n\n", o, s.at(stage).by_object[o].percent());
      success_table(md, s.at(stage), o, p.times_s);
    }
    if (p.masses_kg.size() > 1) {
      md << fmt::format("**combined** ({:.1f} %)\n\n", s.at(stage).all.percent());
      success_table(md, s.at(stage), "", p.times_s);
    }
    md << "How the failures ended: ";
    for (const auto& [how, n] : s.at(stage).failures) md << fmt::format("{} × {}; ", n, how);
    md << fmt::format("judge vs simulation disagreements: {}.\n\n", s.at(stage).judge_disagreements);
  }

  // Fig. 11: commanded vs measured completion time.
  {
    std::string series;
    int k = 0;
    for (const auto& [stage, name] : models) {
      if (!s.count(stage) || stage == "eval-round2-float") continue;
      const fs::path dat = folder / fmt::format("fig11-{}.dat", stage);
      std::ofstream out(dat);
      for (const auto& [T, t] : s.at(stage).by_T) {
        out << T + 0.12 * (k - 1) << ' ' << T + t.mean() << ' ' << std::sqrt(t.variance()) << '\n';
      }
      series += fmt::format("{}'{}' using 1:2:3 with yerrorbars pt 7 title '{}'", series.empty() ? "" : ", ",
                            dat.string(), name);
      ++k;
    }
    if (!series.empty()) {
      const auto problem = plot(fmt::format(
          "set terminal pngcairo size 800,600; set output '{}'; set grid; set xlabel 'commanded T [s]';"
          "set ylabel 'measured t_f [s] (mean, ±1 s.d.)'; set key left top; plot x title 'ideal' lw 1 dt 2, {}\n",
          (folder / "fig11-completion-time.png").string(), series));
      md << "## Completion-time reproducibility (like Fig. 11)\n\n";
      md << (problem ? "(no figure: " + *problem + ")\n\n" : "![Fig. 11](fig11-completion-time.png)\n\n");
      md << "| model |";
      for (double T : p.times_s) md << fmt::format(" {:g} s |", T);
      md << "\n|---|";
      for (std::size_t i = 0; i < p.times_s.size(); ++i) md << "---|";
      md << "\n";
      for (const auto& [stage, name] : models) {
        if (!s.count(stage)) continue;
        md << "| " << name << " |";
        for (double T : p.times_s) {
          const auto it = s.at(stage).by_T.find(T);
          md << (it == s.at(stage).by_T.end() ? " – |" : fmt::format(" {:+.2f} |", it->second.mean()));
        }
        md << "\n";
      }
      md << "\n(mean t_f − T of the successful trials, seconds)\n\n";
    }
  }

  // Fig. 15: loss curves.
  {
    std::string series;
    for (const char* m : {"original", "round1", "round2", "ablation1", "fried_egg", "hamburger_steak"}) {
      const fs::path csv = run / "models" / m / "loss.csv";
      if (!fs::exists(csv)) continue;
      series += fmt::format(
          "{}'{}' using 1:3 with lines title '{} validation', '{}' using 1:2 with lines dt 2 title '{} "
          "training'",
          series.empty() ? "" : ", ", csv.string(), m, csv.string(), m);
    }
    if (!series.empty()) {
      const auto problem = plot(fmt::format(
          "set terminal pngcairo size 900,600; set output '{}'; set datafile separator ','; set key autotitle "
          "columnhead; set logscale y; set grid; set xlabel 'epoch'; set ylabel 'MSE (normalised)'; plot {}\n",
          (folder / "fig15-loss.png").string(), series));
      md << "## Loss curves (like Fig. 15)\n\n";
      md << (problem ? "(no figure: " + *problem + ")\n\n" : "![Fig. 15](fig15-loss.png)\n\n");
      md << "Each model's own curve is in `models/<name>/loss.png`; fine-tuned models start from their parent's "
            "parameters.\n\n";
    }
  }

  // Fig. 14: θ6, θ7 angular velocities at several speeds.
  {
    std::string panels;
    for (const char* stage : {"eval-original", "eval-round2"}) {
      for (const std::size_t j : {std::size_t{5}, std::size_t{6}}) {
        std::string series;
        for (const double T : {3.0, 5.0, 8.0, 13.0}) {
          const fs::path e = stage_folder(run, stage) / "episodes" / fmt::format("center-T{:g}-30g-1.h5", T);
          if (!fs::exists(e)) continue;
          try {
            const std::string dat = load_episode_velocities(
                e, j, (folder / fmt::format("fig14-{}-j{}-T{:g}.dat", stage, j + 1, T)).string());
            series += fmt::format("{}'{}' with lines title 'T = {:g} s'", series.empty() ? "" : ", ", dat, T);
          } catch (const std::exception&) {
          }
        }
        if (!series.empty()) {
          panels += fmt::format("set title '{}: θ{} angular velocity'; plot {}\n", stage, j + 1, series);
        }
      }
    }
    if (!panels.empty()) {
      const auto problem = plot(fmt::format(
          "set terminal pngcairo size 1200,900; set output '{}'; set grid; set xlabel 't [s]'; set ylabel 'rad/s';"
          "set multiplot layout 2,2\n{}unset multiplot\n",
          (folder / "fig14-wrist-velocity.png").string(), panels));
      md << "## Wrist angular velocities at several speeds (like Fig. 14)\n\nThe follower's θ6 and θ7 at the centre "
            "position, 30 g, first attempt.\n\n";
      md << (problem ? "(no figure: " + *problem + ")\n\n" : "![Fig. 14](fig14-wrist-velocity.png)\n\n");
    }
  }

  // Table VI.
  md << "## Untrained objects (like Table VI)\n\n| object | model 2 | after fine-tuning on the object | paper before | "
        "paper after |\n|---|---|---|---|---|\n";
  for (const auto& [o, before, after] :
       {std::tuple{"fried_egg", "72.1 %", "78.8 %"}, std::tuple{"hamburger_steak", "73.1 %", "73.4 %"}}) {
    const auto b = s.find(fmt::format("eval-{}-before", o));
    const auto a = s.find(fmt::format("eval-{}-after", o));
    md << fmt::format(
        "| {} | {} | {} | {} | {} |\n", o,
        b == s.end()
            ? "not run"
            : fmt::format("{:.1f} % ({}/{})", b->second.all.percent(), b->second.all.successes, b->second.all.trials),
        a == s.end()
            ? "not run"
            : fmt::format("{:.1f} % ({}/{})", a->second.all.percent(), a->second.all.successes, a->second.all.trials),
        before, after);
  }
  md << "\n";
  if (!md) throw std::runtime_error("writing " + (folder / "report.md").string() + " failed");
  return folder / "report.md";
}

}  // namespace turner::selfsup

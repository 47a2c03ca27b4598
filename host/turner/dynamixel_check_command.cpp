#include "dynamixel_check_command.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "turner/nn/model_blob.hpp"
#include "turner/nn_host/byte_io.hpp"
#include "turner/selfsup/grid.hpp"
#include "turner/sil/autonomous_trial.hpp"
#include "turner/sil/demonstration_set.hpp"
#include "turner/sil/dynamixel_rig.hpp"

namespace turner::cli {
namespace {

struct Options {
  std::string model;
  std::size_t demonstrations = 48;
  std::vector<double> trial_times{4.0, 8.0, 12.0};
  std::uint64_t seed = 1;
  double perturbation = 0.002;
};

struct Tally {
  int episodes = 0, same_success = 0, both_success = 0, timed = 0;
  double worst_dt = 0.0, sum_dt = 0.0, worst_rms = 0.0;

  void add(const dataset::Episode& sil, const dataset::Episode& dxl) {
    ++episodes;
    if (sil.success == dxl.success) ++same_success;
    if (sil.success && dxl.success) ++both_success;
    if (sil.success && dxl.success && sil.measured_completion_time_s >= 0 && dxl.measured_completion_time_s >= 0) {
      const double dt = std::abs(dxl.measured_completion_time_s - sil.measured_completion_time_s);
      ++timed;
      sum_dt += dt;
      worst_dt = std::max(worst_dt, dt);
    }
    worst_rms = std::max(worst_rms, sil::theta_rms_difference(sil.follower, dxl.follower));
  }
  void print(const char* what) const {
    fmt::print(
        "{}: {} episodes, same success {} of {}; both successful {}; |t_f difference| over {} timed: mean {:.1f} ms, "
        "max {:.1f} ms; follower θ RMS difference max {:.4f} rad\n",
        what, episodes, same_success, episodes, both_success, timed, timed ? 1000.0 * sum_dt / timed : 0.0,
        1000.0 * worst_dt, worst_rms);
  }
};

std::string tf(const dataset::Episode& e) {
  return e.measured_completion_time_s >= 0 ? fmt::format("{:6.3f}", e.measured_completion_time_s)
                                           : std::string("     -");
}

void line(const dataset::Episode& sil, const dataset::Episode& dxl, const char* other = "Dynamixel") {
  fmt::print("  {:<28} SIL {} t_f {}   {} {} t_f {}   θ RMS {:.4f} rad\n", sil.id, sil.success ? "ok  " : "fail",
             tf(sil), other, dxl.success ? "ok  " : "fail", tf(dxl),
             sil::theta_rms_difference(sil.follower, dxl.follower));
  std::fflush(stdout);
}

void print_safe(const char* path, const sil::DemonstrationOutcome& out) {
  if (out.final_mode == wire::Mode::safe) {
    fmt::print("    {}: the device entered SAFE ({})\n", path, wire::safe_reason_text(out.safe_reason));
  }
}

void run(const Options& o) {
  std::vector<sil::DemonstrationCondition> set = sil::paper_demonstration_set();
  if (o.demonstrations < set.size()) set.resize(o.demonstrations);
  Tally demos;
  std::uint32_t worst_cycle = 0;
  for (const double mass : {0.03, 0.09}) {
    std::vector<sil::DemonstrationCondition> conditions;
    for (const auto& c : set) {
      if (c.object.mass_kg == mass) conditions.push_back(c);
    }
    if (conditions.empty()) continue;
    sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, mass), true);
    sil::DynamixelRig rig(session.world(), sil::crane_x7_servos());
    rig.connect();
    for (const auto& c : conditions) {
      const sil::DemonstrationSpec spec = sil::to_spec(c, o.seed);
      const sil::DemonstrationOutcome direct = session.demonstrate(spec);
      const sil::DemonstrationOutcome over_bus = session.demonstrate(spec, rig);
      line(direct.episode, over_bus.episode);
      demos.add(direct.episode, over_bus.episode);
      print_safe("SIL", direct);
      print_safe("Dynamixel", over_bus);
    }
    const auto& f = rig.servos(hal::Arm::follower);
    fmt::print("  ({:.0f} g) follower bus: {} Sync Reads, {} Sync Writes, {} bad packets at the servos\n", mass * 1000,
               f.sync_reads(), f.sync_writes(), f.bad_packets());
  }
  demos.print("demonstrations (teleoperation, four-channel bilateral control)");
  if (o.model.empty()) return;

  const std::vector<std::uint8_t> blob = nn_host::read_file(o.model);
  const auto view = nn::parse_model_blob(blob);
  if (!view) throw std::invalid_argument(o.model + " is not a model blob turner can read");
  const auto path =
      view->scheme == nn::blob::Scheme::float32 ? sil::InferencePath::float32 : sil::InferencePath::fixed_point;
  Tally trials, perturbed_trials, ideal_trials;
  int sil_successes = 0, dxl_successes = 0, perturbed_successes = 0, ideal_successes = 0;
  for (const double mass : {0.03, 0.09}) {
    const sil::ObjectSpec object = sil::object_spec(sil::ObjectKind::pancake, mass);
    sil::SilSession session(object, true);
    std::vector<sil::AutonomousSpec> specs;
    for (int p = 0; p < 9; ++p) {
      for (const double T : o.trial_times) {
        sil::AutonomousSpec s =
            selfsup::to_spec(selfsup::plan_trial("check", {static_cast<sil::GridPosition>(p), T, object}, 1), o.seed);
        std::replace(s.id.begin(), s.id.end(), '/', '-');
        specs.push_back(s);
      }
    }
    std::vector<sil::AutonomousOutcome> direct;
    {
      sil::AutonomousDevice device(session, path, view->dims);
      device.flash(blob);
      for (const auto& s : specs) direct.push_back(device.run(s));
    }
    // The baseline of how much a model's trials change under a perturbation as small as the
    // servos' current resolution: the SIL joint bus with the torque constant off by a little.
    if (o.perturbation > 0.0) {
      sil::ServoParameters servos = sil::crane_x7_servos();
      servos.torque_constant_ratio = 1.0 + o.perturbation;
      sil::AutonomousDevice device(session, path, view->dims, sil::JointPath::sil, servos);
      device.flash(blob);
      for (std::size_t k = 0; k < specs.size(); ++k) {
        const sil::AutonomousOutcome perturbed = device.run(specs[k]);
        line(direct[k].episode, perturbed.episode, "perturbed");
        perturbed_trials.add(direct[k].episode, perturbed.episode);
        perturbed_successes += perturbed.episode.success ? 1 : 0;
      }
    }
    // The same trials with ideal servos (any goal current, any torque at any speed): how much
    // of the model's success rests on what the real servos cannot do.
    std::vector<sil::AutonomousOutcome> ideal;
    {
      sil::AutonomousDevice device(session, path, view->dims, sil::JointPath::sil, sil::ideal_servos());
      device.flash(blob);
      for (const auto& s : specs) ideal.push_back(device.run(s));
    }
    sil::AutonomousDevice device(session, path, view->dims, sil::JointPath::dynamixel);
    device.flash(blob);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const sil::AutonomousOutcome over_bus = device.run(specs[k]);
      ideal_trials.add(direct[k].episode, ideal[k].episode);
      ideal_successes += ideal[k].episode.success ? 1 : 0;
      line(direct[k].episode, over_bus.episode);
      trials.add(direct[k].episode, over_bus.episode);
      sil_successes += direct[k].episode.success ? 1 : 0;
      dxl_successes += over_bus.episode.success ? 1 : 0;
      worst_cycle = std::max(worst_cycle, over_bus.bus_cycle_us);
      if (over_bus.joint_fault.kind != wire::JointFaultKind::none) {
        std::array<char, 256> text{};
        wire::describe(over_bus.joint_fault, text);
        fmt::print("    servo fault: {}\n", text.data());
      }
    }
  }
  trials.print("autonomous trials (the flashed model in AUTONOMOUS mode), Dynamixel against SIL");
  fmt::print("  successes: SIL {} of {}, Dynamixel {}\n", sil_successes, trials.episodes, dxl_successes);
  ideal_trials.print("ideal servos (continuous current, no torque-speed line) against the SIL servos");
  fmt::print("  successes: ideal servos {} of {}\n", ideal_successes, ideal_trials.episodes);
  if (o.perturbation > 0.0) {
    perturbed_trials.print(
        fmt::format("the same trials, SIL with the torque constant {:+.1f} % off, against SIL", 100.0 * o.perturbation)
            .c_str());
    fmt::print("  successes: perturbed {} of {}\n", perturbed_successes, perturbed_trials.episodes);
  }
  fmt::print("worst bus cycle the firmware measured over the pseudo-terminals: {} us\n", worst_cycle);
}

}  // namespace

void add_dynamixel_check_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("dynamixel-check",
                         "Run demonstrations (and a model's autonomous trials) through the SIL joint bus and "
                         "through the Dynamixel driver against emulated servos, and compare");
  cmd->add_option("--model", o->model,
                  "also run this model blob's autonomous trials (9 positions x --times x 2 masses)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--demonstrations", o->demonstrations, "how many of the paper's 48 demonstrations")
      ->capture_default_str();
  cmd->add_option("--times", o->trial_times, "commanded completion times of the trials [s]")->capture_default_str();
  cmd->add_option("--seed", o->seed, "the demonstration set's and trials' seed")->capture_default_str();
  cmd->add_option("--perturbation", o->perturbation,
                  "also run the trials on the SIL bus with the torque constant off by this fraction, as a baseline of "
                  "the model's sensitivity (0: no baseline)")
      ->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace turner::cli

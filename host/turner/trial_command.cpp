#include "trial_command.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "turner/dataset/episode_file.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/nn_host/byte_io.hpp"
#include "turner/selfsup/grid.hpp"
#include "turner/sil/autonomous_trial.hpp"
#include "turner/wire/mode.hpp"

namespace turner::cli {
namespace {

struct Options {
  std::string model;
  std::string position = "center";
  double T_s = 8.0;
  std::string object = "pancake";
  double mass_g = 30.0;
  double yaw_rad = 0.0;
  std::string save;
  int attempt = 0;
  std::uint64_t seed = 1;
};

void run(const Options& o) {
  const std::vector<std::uint8_t> blob = nn_host::read_file(o.model);
  const auto view = nn::parse_model_blob(blob);
  if (!view) throw std::invalid_argument(o.model + " is not a model blob turner can read");
  const auto path =
      view->scheme == nn::blob::Scheme::float32 ? sil::InferencePath::float32 : sil::InferencePath::fixed_point;
  const auto grid = sil::parse_position(o.position);
  if (!grid)
    throw std::invalid_argument("unknown position " + o.position +
                                ": use one of the 3x3 grid's names, e.g. center, upper_left");
  const sil::ObjectKind kind = sil::parse_object(o.object);
  const sil::ObjectSpec object =
      kind == sil::ObjectKind::pancake ? sil::object_spec(kind, o.mass_g / 1000.0) : sil::default_object(kind);
  sil::SilSession session(object, true);
  sil::AutonomousDevice device(session, path, view->dims);
  const wire::ModelIdentity id = device.flash(blob);
  fmt::print("flashed {} ({} x {}, {}, {} bytes, CRC {:08x}), self-test max error {:.2e}\n", o.model, id.layers,
             id.units, path == sil::InferencePath::float32 ? "float32" : "fixed point", id.bytes, id.crc,
             id.self_test_error);
  sil::AutonomousSpec spec;
  spec.id = fmt::format("trial-{}-T{:g}-{:.0f}g", o.position, o.T_s, object.mass_kg * 1000.0);
  spec.position = sil::grid_position(*grid);
  spec.object_yaw_rad = o.yaw_rad;
  spec.commanded_T_s = o.T_s;
  if (o.attempt > 0) {
    // The placement of that attempt in `turner selfsup` and `turner evaluate` (same seed).
    spec = selfsup::to_spec(selfsup::plan_trial("trial", {*grid, o.T_s, object}, o.attempt), o.seed);
    std::replace(spec.id.begin(), spec.id.end(), '/', '-');
  }
  const sil::AutonomousOutcome out = device.run(spec);
  const dataset::Episode& e = out.episode;
  fmt::print("{}: {} (tray image), t_f {}, object on the tray in the simulation: {}\n", e.id,
             e.success ? "success" : "failure",
             e.measured_completion_time_s >= 0
                 ? fmt::format("{:.2f} s (T = {:g} s)", e.measured_completion_time_s, o.T_s)
                 : std::string("not found"),
             e.truth && e.truth->object_on_tray ? "yes" : "no");
  fmt::print(
      "device ended in {}{}; command from the start image ({:.4f}, {:.4f}) m; object ended: {}\n",
      wire::mode_name(out.final_mode),
      out.final_mode == wire::Mode::safe ? std::string(" (") + wire::safe_reason_text(out.safe_reason) + ")" : "",
      e.command.x_m, e.command.y_m, out.object_end);
  if (!o.save.empty()) {
    dataset::write_episode(e, o.save);
    fmt::print("episode written to {}\n", o.save);
  }
}

}  // namespace

void add_trial_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("trial", "One autonomous SIL trial of a model blob through the firmware");
  cmd->add_option("model", o->model, "model blob (fixed point from `turner quantize`, or float from `turner train`)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--position", o->position, "grid position of the object")->capture_default_str();
  cmd->add_option("-T,--completion-time", o->T_s, "commanded completion time T [s]")
      ->check(CLI::Range(3.0, 13.0))
      ->capture_default_str();
  cmd->add_option("--object", o->object, "pancake, fried_egg or hamburger_steak")->capture_default_str();
  cmd->add_option("--mass", o->mass_g, "pancake mass [g]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--yaw", o->yaw_rad, "the object's orientation on the plate [rad]")->capture_default_str();
  cmd->add_option("--save", o->save, "write the episode to this HDF5 file");
  cmd->add_option("--attempt", o->attempt, "place the object as attempt N of this pattern in `turner selfsup`")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "with --attempt: the run's seed")->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace turner::cli

#include "mode_command.hpp"

#include <fmt/core.h>

#include <memory>
#include <optional>

#include "device_session.hpp"
#include "turner/firmware/application.hpp"

namespace turner::cli {
namespace {

struct ModeOptions {
  link::LinkOptions link;
  std::string mode;
  std::optional<float> x, y, T;
};

wire::Mode parse_mode(const std::string& name) {
  if (name == "idle") return wire::Mode::idle;
  if (name == "teleop") return wire::Mode::teleop;
  if (name == "autonomous") return wire::Mode::autonomous;
  return wire::Mode::safe;
}

void run(const ModeOptions& o) {
  DeviceSession s = open_session(o.link);
  const wire::Mode mode = parse_mode(o.mode);
  if (o.x || o.y || o.T) {
    if (!(o.x && o.y && o.T)) throw std::invalid_argument("the task needs all of --x, --y and --T");
    s.client->set_task({*o.x, *o.y, *o.T});
  }
  s.client->set_mode(mode);
  const wire::Status st = s.client->status();
  fmt::print("device on {} is now in {}\n", s.transport->name(), wire::mode_name(st.mode));
  if (mode == wire::Mode::autonomous) {
    fmt::print(
        "autonomous needs a live link: with no packet for {} ms the device enters SAFE; "
        "'turner logs --mode autonomous' runs and records while keeping it\n",
        firmware::kLinkTimeoutTicks * firmware::kPeriod_ms);
  }
}

}  // namespace

void add_mode_command(CLI::App& app) {
  auto o = std::make_shared<ModeOptions>();
  CLI::App* cmd = app.add_subcommand("mode", "Switch a device to idle, teleop, autonomous or safe (idle clears safe)");
  cmd->add_option("mode", o->mode, "idle | teleop | autonomous | safe")
      ->required()
      ->check(CLI::IsMember({"idle", "teleop", "autonomous", "safe"}));
  link::add_link_options(*cmd, o->link);
  cmd->add_option("--x", o->x, "task: object position x on the plate [m]");
  cmd->add_option("--y", o->y, "task: object position y on the plate [m]");
  cmd->add_option("--T", o->T, "task: commanded completion time [s]");
  cmd->callback([o] { run(*o); });
}

}  // namespace turner::cli

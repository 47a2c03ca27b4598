#include "logs_command.hpp"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "device_session.hpp"
#include "turner/dataset/episode_file.hpp"
#include "turner/link/telemetry_recorder.hpp"

namespace turner::cli {
namespace {

struct LogsOptions {
  link::LinkOptions link;
  std::string out;
  std::string id;
  double seconds = 5.0;
  int decimation = 1;
  std::string mode;
  std::optional<float> x, y, T;
};

void run(const LogsOptions& o) {
  if (o.decimation < 1 || o.decimation > 500) throw std::invalid_argument("--decimation must be 1 to 500");
  if (!(o.seconds > 0.0)) throw std::invalid_argument("--seconds must be positive");
  const bool with_leader = o.mode == "teleop" || o.mode == "autonomous";
  if (!o.link.can.empty() && with_leader && o.decimation == 1) {
    fmt::print(stderr,
               "warning: both arms at 500 Hz take 89 % of a 1 Mbit/s CAN bus (108 % with worst-case bit "
               "stuffing); --decimation 2 halves that\n");
  }
  DeviceSession s = open_session(o.link);
  link::TelemetryRecorder recorder;
  s.transport->set_telemetry_sink([&recorder](const wire::TelemetrySample& sample) { recorder.add(sample); });
  wire::TaskCommand task{};
  if (o.x || o.y || o.T) {
    if (!(o.x && o.y && o.T)) throw std::invalid_argument("the task needs all of --x, --y and --T");
    task = {*o.x, *o.y, *o.T};
    s.client->set_task(task);
  }
  const wire::Status before = s.client->status();
  // The mode first, then the stream: a sample sent between the two would belong to the mode
  // before (an idle sample without the leader at the head of a teleop episode).
  if (!o.mode.empty())
    s.client->set_mode(o.mode == "teleop"       ? wire::Mode::teleop
                       : o.mode == "autonomous" ? wire::Mode::autonomous
                                                : wire::Mode::idle);
  s.client->set_telemetry(static_cast<std::uint16_t>(o.decimation));
  const double rate_hz = 500.0 / o.decimation;
  fmt::print("recording {} s of telemetry at {} Hz from the {} device on {}\n", o.seconds, rate_hz,
             wire::device_kind_name(s.hello.kind), s.transport->name());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  auto next_heartbeat = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < end) {
    // The heartbeat keeps autonomous mode alive; telemetry keeps arriving while it waits.
    if (std::chrono::steady_clock::now() >= next_heartbeat) {
      s.client->heartbeat();
      next_heartbeat += std::chrono::milliseconds(100);
    }
    s.transport->receive(std::chrono::milliseconds(20));
  }
  s.client->set_telemetry(0);
  const wire::Status after = s.client->status();
  if (!o.mode.empty() && after.mode != wire::Mode::safe) s.client->set_mode(wire::Mode::idle);
  s.transport->receive(std::chrono::milliseconds(100));

  const std::uint32_t sent = after.telemetry_sent - before.telemetry_sent;
  const std::uint32_t dropped = after.telemetry_dropped - before.telemetry_dropped;
  const std::string id = o.id.empty() ? std::filesystem::path(o.out).stem().string() : o.id;
  dataset::write_episode(recorder.episode(id, rate_hz, task, o.mode == "autonomous"), o.out);
  const long long lost = static_cast<long long>(sent) - static_cast<long long>(recorder.samples());
  fmt::print(
      "recorded {} samples ({} with the leader): the device sent {} and dropped {}; {} lost on the link, {} "
      "gaps in the sequence\n",
      recorder.samples(), recorder.with_leader(), sent, dropped, lost, recorder.lost());
  fmt::print("wrote {}\n", o.out);
  if (after.mode == wire::Mode::safe) {
    fmt::print("the device is in SAFE: {} ('turner mode idle' clears it)\n", wire::safe_reason_text(after.safe_reason));
  }
}

}  // namespace

void add_logs_command(CLI::App& app) {
  auto o = std::make_shared<LogsOptions>();
  CLI::App* cmd = app.add_subcommand("logs", "Stream a device's telemetry into an episode file");
  link::add_link_options(*cmd, o->link);
  cmd->add_option("--out", o->out, "episode file to write (HDF5, the dataset format)")->required();
  cmd->add_option("--id", o->id, "episode id (default: the file name)");
  cmd->add_option("--seconds", o->seconds, "how long to record (default 5)");
  cmd->add_option("--decimation", o->decimation, "one sample every N control ticks: 1 is 500 Hz (default)");
  cmd->add_option("--mode", o->mode, "switch to this mode while recording, back to idle after")
      ->check(CLI::IsMember({"idle", "teleop", "autonomous"}));
  cmd->add_option("--x", o->x, "task: object position x on the plate [m]");
  cmd->add_option("--y", o->y, "task: object position y on the plate [m]");
  cmd->add_option("--T", o->T, "task: commanded completion time [s]");
  cmd->callback([o] { run(*o); });
}

}  // namespace turner::cli

#include "status_command.hpp"

#include <fmt/core.h>

#include <array>
#include <memory>

#include "device_session.hpp"

namespace turner::cli {
namespace {

void show(const link::LinkOptions& options) {
  DeviceSession s = open_session(options);
  const wire::Status st = s.client->status();
  fmt::print("device     {}, protocol {}, on {}\n", wire::device_kind_name(s.hello.kind), s.hello.version,
             s.transport->name());
  fmt::print("capacity   models up to {} x {}, {} bytes a slot; upload chunks of {} bytes\n", s.hello.max_layers,
             s.hello.max_units, s.hello.slot_capacity, s.hello.max_chunk);
  fmt::print("mode       {}{}\n", wire::mode_name(st.mode),
             st.mode == wire::Mode::safe
                 ? fmt::format(" ({}; 'turner mode idle' clears it)", wire::safe_reason_text(st.safe_reason))
                 : "");
  fmt::print("model      {}\n", model_line(st.model));
  if (st.rollbacks > 0) fmt::print("           {} model(s) failed probation and were rolled back\n", st.rollbacks);
  fmt::print("task       {}\n", st.task_set ? fmt::format("x {:.3f} m, y {:.3f} m, T {:.2f} s", st.task.x_m,
                                                          st.task.y_m, st.task.completion_time_s)
                                            : "not set");
  fmt::print("loop       {} ticks of 2 ms, {} overruns, worst tick {} us\n", st.ticks, st.overruns, st.worst_tick_us);
  fmt::print("telemetry  {}, {} samples sent, {} dropped on the device\n",
             st.decimation == 0 ? std::string("off")
                                : fmt::format("every {} tick(s), {} Hz", st.decimation, 500.0 / st.decimation),
             st.telemetry_sent, st.telemetry_dropped);
  fmt::print("link       {} damaged or malformed frames received by the device, {} replies dropped for want of room\n",
             st.link_errors, st.replies_dropped);
  if (st.bus_cycle_us > 0) {
    fmt::print("joint bus  cycle mean {} us, worst {} us (Sync Read out to the last status in) of the 2000 us period\n",
               st.bus_cycle_mean_us, st.bus_cycle_us);
  }
  if (st.joint_fault.kind != wire::JointFaultKind::none) {
    std::array<char, 256> text{};
    wire::describe(st.joint_fault, text);
    fmt::print("servo      {}\n", text.data());
  }
}

}  // namespace

void add_status_command(CLI::App& app) {
  auto options = std::make_shared<link::LinkOptions>();
  CLI::App* cmd = app.add_subcommand("status", "Show a device's mode, model and control-loop figures");
  link::add_link_options(*cmd, *options);
  cmd->callback([options] { show(*options); });
}

}  // namespace turner::cli

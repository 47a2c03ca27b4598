// turner-device: the firmware application as a host process, for the host tool to talk to
// exactly as to a board. Its link is a pseudo-terminal (the path is printed) or a SocketCAN
// interface; its arms are the MuJoCo SIL world, the identified joint model, or two real
// Dynamixel buses (one U2D2 or other serial adapter per arm, or `turner servo-emulator`'s
// pseudo-terminals); its weight slots live in memory or in a file.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <sched.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>

#include "device_loop.hpp"
#include "turner/firmware/can_transport.hpp"
#include "turner/firmware/serial_transport.hpp"
#include "turner/hal/dynamixel/dynamixel_joint_bus.hpp"
#include "turner/hal/model/model_joint_bus.hpp"
#include "turner/hal/sil/pty_link.hpp"
#include "turner/hal/sil/serial_port_link.hpp"
#include "turner/hal/sil/socketcan_link.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/sil_config.hpp"
#include "turner/sil/sil_joint_bus.hpp"

namespace {

using namespace turner;

std::atomic<bool> g_stop{false};

// Away from the plate, wrist clear of its singularity: where the arms wait between trials.
constexpr PerJoint<double> kRestPose = {0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, 0.0};

// Puts a blob into the slots before the device starts, as a factory image would be: it is
// then tried on probation at boot like any committed upload.
void preload(hal::sil::FileFlash& flash, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read model " + path);
  const std::vector<std::uint8_t> blob{std::istreambuf_iterator<char>(in), {}};
  firmware::WeightSlots<hal::sil::FileFlash> slots(flash, device::kSlotBytes);
  const firmware::SlotChoice choice = slots.choose();
  std::uint32_t generation = 0;
  for (std::size_t k = 0; k < firmware::kSlotCount; ++k)
    generation = std::max(generation, slots.record(k, false).generation);
  const auto report = [&](const std::optional<wire::DeviceError>& e) {
    if (!e) return;
    std::array<char, 256> text{};
    wire::describe(*e, text);
    throw std::runtime_error("cannot preload " + path + ": " + text.data());
  };
  report(slots.begin(static_cast<std::uint32_t>(blob.size()), wire::upload_crc(blob), choice.active));
  for (std::size_t at = 0; at < blob.size(); at += 4096) {
    report(slots.write(static_cast<std::uint32_t>(at),
                       std::span<const std::uint8_t>(blob).subspan(at, std::min<std::size_t>(4096, blob.size() - at))));
  }
  report(slots.complete());
  report(slots.seal(generation + 1));
}

template <typename Run>
int with_link(const std::string& can_interface, Run run) {
  if (can_interface.empty()) {
    hal::sil::PtyLink pty;
    fmt::print("turner-device: serial link on {}\n", pty.path());
    std::fflush(stdout);
    firmware::SerialTransport<hal::sil::PtyLink> transport(pty);
    return run(transport, pty.fd());
  }
  hal::sil::SocketCanLink can(can_interface);
  fmt::print("turner-device: CAN link on {} (ISO-TP {:03x}/{:03x}, telemetry {:03x}-{:03x})\n", can_interface,
             wire::kCanHostToDeviceId, wire::kCanDeviceToHostId, wire::kCanTelemetryBaseId,
             wire::kCanTelemetryBaseId + wire::kCanTelemetryIds - 1);
  std::fflush(stdout);
  auto transport = std::make_unique<firmware::CanTransport<hal::sil::SocketCanLink>>(can);
  return run(*transport, can.fd());
}

// A period's replies are awaited this long; what is missing then is missing (the bus
// reports the servo), and the tick still runs on time.
constexpr std::uint32_t kReplyWindow_us = 1500;

using DynamixelBus = hal::dynamixel::DynamixelJointBus<hal::sil::SerialPortLink>;

void await_bus(const hal::sil::SerialPortLink& leader, const hal::sil::SerialPortLink& follower, int timeout_ns) {
  pollfd p[2] = {{leader.fd(), POLLIN, 0}, {follower.fd(), POLLIN, 0}};
  const timespec t{0, timeout_ns};
  ppoll(p, 2, &t, nullptr);
}

// The servos' setup, before the loop starts: current mode, limits, watchdog, torque on.
void set_up(DynamixelBus& bus, const hal::sil::SerialPortLink& leader, const hal::sil::SerialPortLink& follower) {
  const hal::sil::HostClock clock;
  for (;;) {
    const hal::dynamixel::SetupState s = bus.setup(clock.now_us());
    if (s == hal::dynamixel::SetupState::done) return;
    if (s == hal::dynamixel::SetupState::failed) {
      std::array<char, 256> text{};
      wire::describe(bus.fault(), text);
      throw std::runtime_error(std::string("the servos' setup failed: ") + text.data());
    }
    await_bus(leader, follower, 200'000);
  }
}

// A 2 ms loop on a desktop kernel: real-time priority where the user may have it (root, or
// an rtprio limit), so that a busy machine does not steal whole periods from the servos.
void ask_for_real_time(const char* who) {
  sched_param p{};
  p.sched_priority = 50;
  if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
    fmt::print("{}: running at real-time priority (SCHED_FIFO 50)\n", who);
  } else {
    fmt::print(
        "{}: no real-time priority ({}); periods may be missed on a busy machine: run as root or set an "
        "rtprio limit\n",
        who, std::strerror(errno));
  }
}

int run_dynamixel(hal::sil::SerialPortLink& leader, hal::sil::SerialPortLink& follower, std::uint32_t baud,
                  const std::string& can_interface, const device::DeviceParts& parts) {
  hal::dynamixel::ArmServoConfig servos = hal::dynamixel::crane_x7_servos();
  servos.baud = baud;
  DynamixelBus bus(leader, follower, servos, servos);
  ask_for_real_time("turner-device");
  set_up(bus, leader, follower);
  fmt::print("turner-device: servos set up on {} (leader) and {} (follower) at {} baud\n", leader.path(),
             follower.path(), baud);
  std::fflush(stdout);
  const auto begin = [&](const hal::sil::HostClock& clock) {
    const std::uint32_t start = clock.now_us();
    bus.request(start);
    while (!bus.complete() && clock.now_us() - start < kReplyWindow_us) {
      await_bus(leader, follower, 100'000);
      bus.poll(clock.now_us());
    }
  };
  return with_link(can_interface, [&](auto& link, int fd) {
    return device::run_device(
        bus, begin, [] {}, link, fd, parts);
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"turner-device: the firmware as a host process, on a pseudo-terminal or a CAN interface"};
  bool pty = false;
  std::string can_interface, plant = "mujoco", storage, model, leader_bus, follower_bus;
  std::uint32_t baud = 3'000'000;
  double seconds = 0.0;
  auto* serial_flag = app.add_flag("--pty", pty, "serial link on a new pseudo-terminal (its path is printed)");
  auto* can_option = app.add_option("--can", can_interface, "CAN link on this SocketCAN interface (e.g. vcan0)");
  serial_flag->excludes(can_option);
  app.add_option("--plant", plant,
                 "the arms: mujoco (the SIL world), model (the identified joint model) or dynamixel (two servo buses)")
      ->check(CLI::IsMember({"mujoco", "model", "dynamixel"}));
  app.add_option("--leader-bus", leader_bus,
                 "with --plant dynamixel: the leader arm's serial port (e.g. /dev/ttyUSB0)");
  app.add_option("--follower-bus", follower_bus, "with --plant dynamixel: the follower arm's serial port");
  app.add_option("--baud", baud, "with --plant dynamixel: the buses' baud rate (the CRANE-X7's: 3000000)");
  app.add_option("--storage", storage, "keep the weight slots in this file (default: memory)");
  app.add_option("--model", model, "a model blob to put in the slots before starting")->check(CLI::ExistingFile);
  app.add_option("--seconds", seconds, "stop after this long (default: until SIGINT or SIGTERM)");
  CLI11_PARSE(app, argc, argv);
  if (!pty && can_interface.empty()) {
    fmt::print(stderr, "turner-device: choose a link: --pty or --can IFACE\n");
    return 2;
  }
  if (plant == "dynamixel" && (leader_bus.empty() || follower_bus.empty())) {
    fmt::print(stderr, "turner-device: --plant dynamixel needs --leader-bus PORT and --follower-bus PORT\n");
    return 2;
  }
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });
  try {
    hal::sil::FileFlash flash(storage, firmware::kSlotCount * device::kSlotBytes, device::kSectorBytes);
    if (!model.empty()) preload(flash, model);
    if (plant == "model") {
      const control::ControllerConfig config = control::paper_config();
      PerJoint<float> start{};
      for (std::size_t i = 0; i < kJointCount; ++i) start[i] = static_cast<float>(kRestPose[i]);
      hal::model::ModelJointBus bus(config.leader, config.follower, start, crane_x7::kControlPeriod_s);
      const device::DeviceParts parts{flash, config, seconds, g_stop};
      return with_link(can_interface, [&](auto& link, int fd) {
        return device::run_device(
            bus, [](auto&) {}, [] {}, link, fd, parts);
      });
    }
    if (plant == "dynamixel") {
      // The ports first: a wrong path is refused before the world is loaded.
      hal::sil::SerialPortLink leader(leader_bus, baud), follower(follower_bus, baud);
      // The SIL world's identified arms: the controller as the SIL and the emulated servos
      // have it (a real pair would be configured with its own identification).
      sil::World world(sil::default_object(sil::ObjectKind::pancake));
      const control::ControllerConfig config = sil::sil_controller_config(world);
      const device::DeviceParts parts{flash, config, seconds, g_stop};
      return run_dynamixel(leader, follower, baud, can_interface, parts);
    }
    sil::World world(sil::default_object(sil::ObjectKind::pancake));
    world.reset(kRestPose, kRestPose, sil::grid_position(sil::GridPosition::center), 0.0);
    sil::SilJointBus bus(world, sil::crane_x7_servos());
    const control::ControllerConfig config = sil::sil_controller_config(world);
    const device::DeviceParts parts{flash, config, seconds, g_stop};
    const auto advance = [&bus] {
      bus.advance(crane_x7::kControlPeriod_s,
                  [](double, const PerJoint<double>&, const PerJoint<double>&) { return PerJoint<double>{}; });
    };
    return with_link(can_interface, [&](auto& link, int fd) {
      return device::run_device(
          bus, [](auto&) {}, advance, link, fd, parts);
    });
  } catch (const std::exception& e) {
    fmt::print(stderr, "turner-device: error: {}\n", e.what());
    return 1;
  }
}

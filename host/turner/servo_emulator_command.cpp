#include "servo_emulator_command.hpp"

#include <fmt/core.h>
#include <poll.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <regex>
#include <stdexcept>
#include <vector>

#include "turner/hal/dynamixel/emulated_servos.hpp"
#include "turner/hal/sil/pty_link.hpp"
#include "turner/sil/dynamixel_rig.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/sil_joint_bus.hpp"

namespace turner::cli {
namespace {

namespace fs = std::filesystem;
std::atomic<bool> g_stop{false};

constexpr PerJoint<double> kRestPose = {0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, 0.0};
constexpr double kPeriod_s = 0.002;

// ARM:JOINT:KIND@SECONDS, e.g. follower:4:silent@2.5.
struct Fault {
  hal::Arm arm = hal::Arm::follower;
  std::size_t joint_index = 0;
  std::string kind;
  double at_s = 0.0;
  bool done = false;
};

std::uint8_t hardware_bits(const std::string& kind) {
  if (kind == "voltage") return 0x01;
  if (kind == "overheating") return 0x04;
  if (kind == "encoder") return 0x08;
  if (kind == "shock") return 0x10;
  if (kind == "overload") return 0x20;
  return 0;
}

Fault parse_fault(const std::string& text) {
  static const std::regex form(R"((leader|follower):([1-8]):([a-z]+)@([0-9.]+))");
  std::smatch m;
  if (!std::regex_match(text, m, form) || (m[3] != "silent" && m[3] != "late" && hardware_bits(m[3]) == 0)) {
    throw std::invalid_argument(
        "fault '" + text +
        "' is not ARM:JOINT:KIND@SECONDS (ARM leader or follower, JOINT 1-8, KIND silent, late, "
        "overload, overheating, shock, encoder or voltage), e.g. follower:4:silent@2.5");
  }
  Fault f;
  f.arm = m[1] == "leader" ? hal::Arm::leader : hal::Arm::follower;
  f.joint_index = std::stoul(m[2]) - 1;
  f.kind = m[3];
  f.at_s = std::stod(m[4]);
  return f;
}

struct Options {
  std::string links;
  double seconds = 0.0;
  std::vector<std::string> faults;
};

struct Bus {
  hal::sil::PtyLink pty;
  hal::dynamixel::EmulatedServos servos{hal::dynamixel::crane_x7_servos()};
  std::uint32_t writes_seen = 0;

  void serve() {
    std::uint8_t chunk[512];
    for (std::size_t n; (n = pty.read(chunk)) > 0;) servos.receive(std::span<const std::uint8_t>(chunk, n));
    send();
  }
  void send() {
    const std::span<const std::uint8_t> out = servos.outbox();
    std::size_t at = 0;
    // A firmware that stopped reading fills the pty: what does not fit is lost, as on a bus.
    for (int tries = 0; at < out.size() && tries < 100; ++tries) at += pty.write(out.subspan(at));
    servos.clear_outbox();
  }
};

void link_path(const std::string& dir, const char* name, const std::string& target) {
  const fs::path p = fs::path(dir) / name;
  std::error_code ec;
  fs::remove(p, ec);
  fs::create_symlink(target, p);
}

int run(const Options& o) {
  std::vector<Fault> faults;
  for (const std::string& f : o.faults) faults.push_back(parse_fault(f));
  sil::World world(sil::default_object(sil::ObjectKind::pancake));
  world.reset(kRestPose, kRestPose, sil::grid_position(sil::GridPosition::center), 0.0);
  sil::SilJointBus plant(world, sil::crane_x7_servos());
  auto leader = std::make_unique<Bus>(), follower = std::make_unique<Bus>();
  if (!o.links.empty()) {
    fs::create_directories(o.links);
    link_path(o.links, "leader", leader->pty.path());
    link_path(o.links, "follower", follower->pty.path());
  }
  fmt::print("turner servo-emulator: leader bus on {}, follower bus on {} (Protocol 2.0, IDs 2-9)\n",
             leader->pty.path(), follower->pty.path());
  std::fflush(stdout);
  // The servos answer within the firmware's period even on a busy machine, where allowed.
  sched_param priority{};
  priority.sched_priority = 50;
  if (sched_setscheduler(0, SCHED_FIFO, &priority) != 0) {
    fmt::print("turner servo-emulator: no real-time priority; on a busy machine replies may come late\n");
  }
  std::signal(SIGINT, [](int) { g_stop = true; });
  std::signal(SIGTERM, [](int) { g_stop = true; });

  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  auto last_step = started;
  const auto present = [&] {
    leader->servos.set_present(
        sil::as_float(world.angles(sil::ArmSide::leader)), sil::as_float(world.velocities(sil::ArmSide::leader)),
        sil::as_float(plant.bank(hal::Arm::leader).applied(world.velocities(sil::ArmSide::leader))));
    follower->servos.set_present(
        sil::as_float(world.angles(sil::ArmSide::follower)), sil::as_float(world.velocities(sil::ArmSide::follower)),
        sil::as_float(plant.bank(hal::Arm::follower).applied(world.velocities(sil::ArmSide::follower))));
  };
  present();
  bool reported_setup = false;
  const auto set_up = [](const hal::dynamixel::EmulatedServos& e) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (!e.torque_enabled(i) || e.operating_mode(i) != hal::dynamixel::kCurrentControlMode) return false;
    }
    return true;
  };
  while (!g_stop.load() && (o.seconds <= 0.0 || Clock::now() - started < std::chrono::duration<double>(o.seconds))) {
    pollfd p[2] = {{leader->pty.fd(), POLLIN, 0}, {follower->pty.fd(), POLLIN, 0}};
    poll(p, 2, 1);
    leader->serve();
    follower->serve();
    if (!reported_setup && set_up(leader->servos) && set_up(follower->servos)) {
      reported_setup = true;
      fmt::print("turner servo-emulator: all 16 servos in current mode, torque on\n");
      std::fflush(stdout);
    }
    // The plant moves one period per period the firmware drove (both arms' Sync Writes), and
    // on by itself when it is not driven, so that time does not stop with the firmware.
    const bool driven =
        leader->servos.sync_writes() > leader->writes_seen && follower->servos.sync_writes() > follower->writes_seen;
    const bool idle_too_long = Clock::now() - last_step > std::chrono::milliseconds(4);
    if (!driven && !idle_too_long) continue;
    leader->writes_seen = leader->servos.sync_writes();
    follower->writes_seen = follower->servos.sync_writes();
    for (Fault& f : faults) {
      if (f.done || world.time() < f.at_s) continue;
      f.done = true;
      hal::dynamixel::EmulatedServos& s = (f.arm == hal::Arm::leader ? leader : follower)->servos;
      if (f.kind == "silent")
        s.set_silent(f.joint_index, true);
      else if (f.kind == "late")
        s.set_late(f.joint_index, true);
      else
        s.raise_hardware_error(f.joint_index, hardware_bits(f.kind));
      fmt::print("turner servo-emulator: {} joint {} {} at {:.3f} s\n",
                 f.arm == hal::Arm::leader ? "leader" : "follower", f.joint_index + 1, f.kind, world.time());
      std::fflush(stdout);
    }
    plant.write_torques(hal::Arm::leader, leader->servos.goal_torque());
    plant.write_torques(hal::Arm::follower, follower->servos.goal_torque());
    plant.advance(kPeriod_s,
                  [](double, const PerJoint<double>&, const PerJoint<double>&) { return PerJoint<double>{}; });
    present();
    // Held replies of late servos come after the period they answered.
    leader->servos.release_late();
    follower->servos.release_late();
    leader->send();
    follower->send();
    last_step = Clock::now();
  }
  return 0;
}

}  // namespace

void add_servo_emulator_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("servo-emulator",
                                   "Emulate the SIL arms' Dynamixel servos on two pseudo-terminals (for turner-device "
                                   "--plant dynamixel or a board's UARTs)");
  c->add_option("--links", o->links, "also make DIR/leader and DIR/follower links to the pseudo-terminals");
  c->add_option("--seconds", o->seconds, "stop after this long (default: until SIGINT or SIGTERM)");
  c->add_option("--fault", o->faults,
                "make a servo fail at a simulated time: ARM:JOINT:KIND@SECONDS, KIND silent, late, overload, "
                "overheating, shock, encoder or voltage (repeatable)");
  c->callback([o] {
    if (const int rc = run(*o); rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace turner::cli

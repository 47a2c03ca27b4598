#include "turner/sil/dynamixel_rig.hpp"

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace turner::sil {
namespace {

// A byte in flight through a pseudo-terminal arrives within microseconds; a second means the
// other end is gone.
constexpr int kStall_ms = 1000;

void wait_readable(int fd, const char* what) {
  pollfd p{fd, POLLIN, 0};
  const int ready = ::poll(&p, 1, kStall_ms);
  if (ready <= 0) throw std::runtime_error(std::string("Dynamixel emulation: the ") + what + " stalled");
}

}  // namespace

PerJoint<float> as_float(const PerJoint<double>& v) {
  PerJoint<float> out{};
  for (std::size_t i = 0; i < kJointCount; ++i) out[i] = static_cast<float>(v[i]);
  return out;
}

double theta_rms_difference(const std::vector<control::ArmResponse>& a, const std::vector<control::ArmResponse>& b) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const double d = static_cast<double>(a[k].theta[j]) - static_cast<double>(b[k].theta[j]);
      sum += d * d;
      ++n;
    }
  }
  return n == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(n));
}

namespace {

std::string describe(const wire::JointFault& f) {
  char text[200];
  wire::describe(f, text);
  return text;
}

}  // namespace

DynamixelRig::End::End(std::uint32_t baud) : port(pty.path(), baud) {}

DynamixelRig::DynamixelRig(World& world, const ServoParameters& servo_model,
                           const hal::dynamixel::ArmServoConfig& servos)
    : world_(world),
      plant_(world, servo_model),
      leader_end_(servos.baud),
      follower_end_(servos.baud),
      leader_servos_(servos),
      follower_servos_(servos),
      bus_(leader_end_.port, follower_end_.port, servos, servos) {}

std::uint32_t DynamixelRig::now_us() const {
  using namespace std::chrono;
  return static_cast<std::uint32_t>(duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count());
}

// Whatever the firmware wrote reaches the servos, and their replies go back into the pty.
void DynamixelRig::exchange(End& end, hal::dynamixel::EmulatedServos& servos) {
  std::uint8_t chunk[512];
  while (end.servo_read < end.port.bytes_written()) {
    wait_readable(end.pty.fd(), "firmware-to-servo direction");
    const std::size_t n = end.pty.read(chunk);
    servos.receive(std::span<const std::uint8_t>(chunk, n));
    end.servo_read += n;
  }
  const std::span<const std::uint8_t> out = servos.outbox();
  std::size_t at = 0;
  while (at < out.size()) {
    const std::size_t n = end.pty.write(out.subspan(at));
    if (n == 0) wait_readable(end.port.fd(), "servo-to-firmware direction");
    at += n;
    end.servo_written += n;
    bus_.poll(now_us());
  }
  servos.clear_outbox();
}

// The driver takes in every reply the servos sent.
void DynamixelRig::settle_driver() {
  for (End* end : {&leader_end_, &follower_end_}) {
    while (end->port.bytes_read() < end->servo_written) {
      wait_readable(end->port.fd(), "servo-to-firmware direction");
      bus_.poll(now_us());
    }
  }
}

void DynamixelRig::connect() {
  const auto started = std::chrono::steady_clock::now();
  for (;;) {
    const hal::dynamixel::SetupState s = bus_.setup(now_us());
    if (s == hal::dynamixel::SetupState::done) return;
    if (s == hal::dynamixel::SetupState::failed) {
      throw std::runtime_error("the servos' setup failed: " + describe(bus_.fault()));
    }
    exchange(leader_end_, leader_servos_);
    exchange(follower_end_, follower_servos_);
    settle_driver();
    if (std::chrono::steady_clock::now() - started > std::chrono::seconds(10)) {
      throw std::runtime_error("the servos' setup did not finish within 10 s");
    }
  }
}

void DynamixelRig::begin_period() {
  leader_servos_.set_present(as_float(world_.angles(ArmSide::leader)), as_float(world_.velocities(ArmSide::leader)),
                             as_float(plant_.bank(hal::Arm::leader).applied(world_.velocities(ArmSide::leader))));
  follower_servos_.set_present(as_float(world_.angles(ArmSide::follower)),
                               as_float(world_.velocities(ArmSide::follower)),
                               as_float(plant_.bank(hal::Arm::follower).applied(world_.velocities(ArmSide::follower))));
  bus_.request(now_us());
  exchange(leader_end_, leader_servos_);
  exchange(follower_end_, follower_servos_);
  settle_driver();
}

void DynamixelRig::deliver_commands() {
  exchange(leader_end_, leader_servos_);
  exchange(follower_end_, follower_servos_);
  settle_driver();
  plant_.write_torques(hal::Arm::leader, leader_servos_.goal_torque());
  plant_.write_torques(hal::Arm::follower, follower_servos_.goal_torque());
}

void DynamixelRig::release_late() {
  leader_servos_.release_late();
  follower_servos_.release_late();
  exchange(leader_end_, leader_servos_);
  exchange(follower_end_, follower_servos_);
  settle_driver();
}

}  // namespace turner::sil

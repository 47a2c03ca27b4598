// The JointBus of two CRANE-X7 arms on two Dynamixel buses (one port each, as with two
// U2D2 adapters or two UARTs): both buses work at once, so a period costs one bus cycle,
// not two.
//
// The main loop drives it: setup() until done, then per period request() at its start,
// poll() until complete() (or the reply window is over), and the application's tick, whose
// read_angles() and write_torques() land here.
#pragma once

#include "turner/hal/dynamixel/arm_servos.hpp"
#include "turner/hal/joint_bus.hpp"

namespace turner::hal::dynamixel {

template <ByteLink Port>
class DynamixelJointBus {
 public:
  DynamixelJointBus(Port& leader, Port& follower, const ArmServoConfig& leader_servos,
                    const ArmServoConfig& follower_servos)
      : leader_(leader, leader_servos, 0), follower_(follower, follower_servos, 1) {}

  SetupState setup(std::uint32_t now_us) {
    const SetupState l = leader_.setup(now_us);
    const SetupState f = follower_.setup(now_us);
    if (l == SetupState::failed || f == SetupState::failed) return SetupState::failed;
    return l == SetupState::done && f == SetupState::done ? SetupState::done : SetupState::in_progress;
  }

  void request(std::uint32_t now_us) {
    leader_.request(now_us);
    follower_.request(now_us);
  }
  void poll(std::uint32_t now_us) {
    leader_.poll(now_us);
    follower_.poll(now_us);
  }
  [[nodiscard]] bool complete() const { return leader_.complete() && follower_.complete(); }

  bool read_angles(Arm arm, PerJoint<float>& angle) { return servos(arm).read_angles(angle); }
  bool write_torques(Arm arm, const PerJoint<float>& torque) { return servos(arm).write_torques(torque); }

  // The one fault the status names. Of two, a fault that stays before one that passes, and
  // of two that pass the longer silence (the leader's on a tie): under load one bus can miss a
  // period's deadline while a servo on the other has been silent for many, and the SAFE
  // this puts the firmware in is that servo's.
  [[nodiscard]] const wire::JointFault& fault() const {
    const wire::JointFault& l = leader_.fault();
    const wire::JointFault& f = follower_.fault();
    if (l.kind == wire::JointFaultKind::none) return f;
    if (f.kind == wire::JointFaultKind::none) return l;
    if (leader_.fault_latched() != follower_.fault_latched()) return leader_.fault_latched() ? l : f;
    return follower_.periods_missing() > leader_.periods_missing() ? f : l;
  }
  void clear_fault() {
    leader_.clear_fault();
    follower_.clear_fault();
  }
  // The slower bus's worst cycle: the figure that has to fit the period.
  [[nodiscard]] std::uint32_t worst_cycle_us() const {
    const std::uint32_t l = leader_.timing().worst_cycle_us, f = follower_.timing().worst_cycle_us;
    return l > f ? l : f;
  }

  // The mean cycle over both buses' whole periods.
  [[nodiscard]] std::uint32_t mean_cycle_us() const {
    const BusTiming& l = leader_.timing();
    const BusTiming& f = follower_.timing();
    const std::uint64_t n = l.cycles + f.cycles;
    return n == 0 ? 0 : static_cast<std::uint32_t>((l.total_cycle_us + f.total_cycle_us) / n);
  }

  [[nodiscard]] ArmServos<Port>& servos(Arm arm) { return arm == Arm::leader ? leader_ : follower_; }
  [[nodiscard]] const ArmServos<Port>& servos(Arm arm) const { return arm == Arm::leader ? leader_ : follower_; }

 private:
  ArmServos<Port> leader_;
  ArmServos<Port> follower_;
};

}  // namespace turner::hal::dynamixel

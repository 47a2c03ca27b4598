// One 2 ms period of four-channel teleoperation over a joint bus: read both arms, run the
// bilateral controller, write both arms. A period in which an arm's angles do not arrive or
// its torques cannot be sent is reported, not hidden; what to do about it (SAFE mode) is the
// application's decision.
#pragma once

#include "turner/control/bilateral_controller.hpp"
#include "turner/hal/joint_bus.hpp"

namespace turner::firmware {

enum class TickStatus : std::uint8_t { ok, angles_missing, torques_not_sent, limit_fault };

template <hal::JointBus Bus>
class TeleopLoop {
 public:
  TeleopLoop(Bus& bus, control::BilateralController& controller) : bus_(bus), controller_(controller) {}

  // Primes the controller with both arms' current angles.
  bool start() {
    PerJoint<float> leader{}, follower{};
    if (!bus_.read_angles(hal::Arm::leader, leader) || !bus_.read_angles(hal::Arm::follower, follower)) return false;
    controller_.reset(leader, follower);
    return true;
  }

  TickStatus tick() {
    PerJoint<float> leader{}, follower{};
    if (!bus_.read_angles(hal::Arm::leader, leader) || !bus_.read_angles(hal::Arm::follower, follower)) {
      return TickStatus::angles_missing;
    }
    const control::BilateralStep& step = controller_.tick(leader, follower);
    const bool sent = bus_.write_torques(hal::Arm::leader, step.leader.tau_motor) &&
                      bus_.write_torques(hal::Arm::follower, step.follower.tau_motor);
    if (!sent) return TickStatus::torques_not_sent;
    if (step.leader.limits.faulted() || step.follower.limits.faulted()) return TickStatus::limit_fault;
    return TickStatus::ok;
  }

  [[nodiscard]] const control::BilateralStep& step() const { return controller_.step(); }

 private:
  Bus& bus_;
  control::BilateralController& controller_;
};

}  // namespace turner::firmware

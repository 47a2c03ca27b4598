// The SIL backend of the firmware's joint bus: both arms of the MuJoCo world behind their
// servos, in lock-step with the firmware. The firmware reads and writes as it would on the
// robot; the simulation then advances one control period, in which the operator's hand
// (anything with a torque(time, θ_l, θ̇_l) call) acts on the leader at every physics step.
#pragma once

#include <cstdint>

#include "turner/hal/joint_bus.hpp"
#include "turner/sil/servo.hpp"
#include "turner/sil/world.hpp"

namespace turner::sil {

class SilJointBus {
 public:
  SilJointBus(World& world, const ServoParameters& servos) : world_(world), leader_(servos), follower_(servos) {}

  bool read_angles(hal::Arm arm, PerJoint<float>& angle) const {
    angle = bank(arm).encoder(world_.angles(side(arm)));
    return true;
  }

  bool write_torques(hal::Arm arm, const PerJoint<float>& torque) {
    (arm == hal::Arm::leader ? leader_ : follower_).command(torque);
    return true;
  }

  // One control period of physics: the commands sent last period act now (the bus delay).
  template <typename Hand>
  void advance(double period_s, Hand&& hand) {
    leader_.advance();
    follower_.advance();
    const int steps = static_cast<int>(period_s / World::kTimestep_s + 0.5);
    for (int s = 0; s < steps; ++s) {
      const PerJoint<double> h =
          hand(world_.time(), world_.angles(ArmSide::leader), world_.velocities(ArmSide::leader));
      world_.step(leader_.applied(world_.velocities(ArmSide::leader)),
                  follower_.applied(world_.velocities(ArmSide::follower)), h);
    }
  }

  void reset() {
    leader_.reset();
    follower_.reset();
  }

  [[nodiscard]] const ServoBank& bank(hal::Arm arm) const { return arm == hal::Arm::leader ? leader_ : follower_; }

 private:
  static ArmSide side(hal::Arm arm) { return arm == hal::Arm::leader ? ArmSide::leader : ArmSide::follower; }

  World& world_;
  ServoBank leader_;
  ServoBank follower_;
};

static_assert(hal::JointBus<SilJointBus>);

// The arms as a trial drives them period by period: begin_period() before the firmware's
// tick, advance() after it. Here the firmware's bus is the SIL joint bus itself; the
// DynamixelRig puts the servos' protocol in between.
class SilRig {
 public:
  using Bus = SilJointBus;
  SilRig(World& world, const ServoParameters& servos) : bus_(world, servos) {}
  [[nodiscard]] SilJointBus& bus() { return bus_; }
  void begin_period() {}
  template <typename Hand>
  void advance(double period_s, Hand&& hand) {
    bus_.advance(period_s, hand);
  }
  void reset() { bus_.reset(); }

 private:
  SilJointBus bus_;
};

}  // namespace turner::sil

// A JointBus over two simulated arms with the identified dynamics of eqs. (9)–(16), for
// firmware images on boards with no robot attached (QEMU) and for host checks. Writing an
// arm's torques advances that arm by one control period under them.
#pragma once

#include "turner/hal/joint_bus.hpp"
#include "turner/plant/decoupled_arm_plant.hpp"

namespace turner::hal::model {

class ModelJointBus {
 public:
  ModelJointBus(const control::ArmModel& leader, const control::ArmModel& follower, const PerJoint<float>& theta,
                float period_s)
      : leader_(leader, theta), follower_(follower, theta), period_s_(period_s) {}

  bool read_angles(Arm arm, PerJoint<float>& angle) const {
    angle = plant(arm).encoder(kEncoderCounts);
    return true;
  }

  bool write_torques(Arm arm, const PerJoint<float>& torque) {
    arm_plant(arm).advance(torque, period_s_, kSubsteps,
                           [](const PerJoint<float>&, const PerJoint<float>&) { return PerJoint<float>{}; });
    return true;
  }

  [[nodiscard]] const plant::DecoupledArmPlant& plant(Arm arm) const {
    return arm == Arm::leader ? leader_ : follower_;
  }

 private:
  static constexpr float kEncoderCounts = 4096.0f;
  static constexpr int kSubsteps = 20;

  plant::DecoupledArmPlant& arm_plant(Arm arm) { return arm == Arm::leader ? leader_ : follower_; }

  plant::DecoupledArmPlant leader_;
  plant::DecoupledArmPlant follower_;
  float period_s_;
};

static_assert(JointBus<ModelJointBus>);

}  // namespace turner::hal::model

// The servos between the firmware and the simulated joints: what a Dynamixel in current
// mode does to the signals. Angles are read through a 4096-count encoder; a torque command
// becomes a current through the firmware's assumed torque constant and back into a torque
// through the servo's real one (they may differ: published constants disagree by 25–50 %),
// clipped by the current limit; and it acts one control period after it was sent, the
// sensing/actuation delay of the real bus.
#pragma once

#include "turner/robot/joints.hpp"

namespace turner::sil {

struct ServoParameters {
  double counts_per_rev = 4096.0;
  double torque_constant_ratio = 1.0;  // real torque constant / the firmware's assumed one
  PerJoint<double> torque_limit{};     // the current limit as a torque [N·m]
  // The servo's current resolution as a torque step [N·m]; 0: continuous. A Dynamixel takes
  // its goal current in 2.69 mA units: 4.8 mN·m on an XM430-W350, 6.5 on the XM540-W270.
  PerJoint<double> torque_step{};
};

ServoParameters crane_x7_servos();
// The same with the goal current in the servos' own 2.69 mA steps (what the Dynamixel path
// gets through its protocol), for comparing the two paths.
ServoParameters crane_x7_servos_in_current_steps();

class ServoBank {
 public:
  explicit ServoBank(const ServoParameters& parameters) : parameters_(parameters) {}

  [[nodiscard]] PerJoint<float> encoder(const PerJoint<double>& theta) const;

  // The command sent this period; it takes effect at the next advance().
  void command(const PerJoint<float>& torque);
  void advance();
  // The torque the servos apply during the current period.
  [[nodiscard]] const PerJoint<double>& applied() const { return applied_; }
  void reset();

 private:
  ServoParameters parameters_;
  PerJoint<double> pending_{};
  PerJoint<double> applied_{};
};

}  // namespace turner::sil

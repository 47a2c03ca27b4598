// The servos between the firmware and the simulated joints: what a Dynamixel in current
// mode does to the signals, as its data sheet has it. Angles are read through a 4096-count
// encoder; a torque command becomes a goal current in the servo's 2.69 mA units through the
// firmware's assumed torque constant and back into a torque through the servo's real one
// (they may differ: published constants disagree by 25–50 %), clipped by the stall torque; it
// acts one control period after it was sent, the sensing/actuation delay of the real bus; and
// the motor's supply voltage against its back-EMF bounds the torque on the torque–speed line,
// from the stall torque at rest to none at the no-load speed (XM430-W350, XM540-W270 at 12 V).
#pragma once

#include "turner/robot/joints.hpp"

namespace turner::sil {

struct ServoParameters {
  double counts_per_rev = 4096.0;
  double torque_constant_ratio = 1.0;  // real torque constant / the firmware's assumed one
  PerJoint<double> torque_limit{};     // the stall torque [N·m]
  // The servo's current resolution as a torque step [N·m]; 0: continuous. A Dynamixel takes
  // its goal current in 2.69 mA units: 4.8 mN·m on an XM430-W350, 6.5 on the XM540-W270.
  PerJoint<double> torque_step{};
  // The no-load speed of the output shaft [rad/s]; 0: no torque–speed line.
  PerJoint<double> no_load_speed{};
};

// The CRANE-X7's servos as their data sheets have them: every effect above.
ServoParameters crane_x7_servos();
// An ideal servo for comparison: the same limits, but any goal current and any torque at
// any speed up to the stall torque.
ServoParameters ideal_servos();

// The torque a motor on the line can give at joint speed omega: in the direction of motion at
// most limit·(1 − ω/ω₀) (negative beyond ω₀: the back-EMF brakes), against it the limit.
[[nodiscard]] double torque_speed_bound(double torque, double omega, double limit, double no_load_speed);

class ServoBank {
 public:
  explicit ServoBank(const ServoParameters& parameters) : parameters_(parameters) {}

  [[nodiscard]] PerJoint<float> encoder(const PerJoint<double>& theta) const;

  // The command sent this period; it takes effect at the next advance().
  void command(const PerJoint<float>& torque);
  void advance();
  // The torque the servos apply during the current period at joint speeds omega.
  [[nodiscard]] PerJoint<double> applied(const PerJoint<double>& omega) const;
  void reset();

 private:
  ServoParameters parameters_;
  PerJoint<double> pending_{};
  PerJoint<double> applied_{};
};

}  // namespace turner::sil

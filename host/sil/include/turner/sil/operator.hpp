// The simulated human at the leader arm. From the task plan it works out, as a skilled
// operator does, the joint motion that puts the follower's turner where the plan says (the
// follower copies the leader under bilateral control), tilting the turner against the
// object's inertia while it carries it: the blade leans so that gravity and the inertial
// force together press the object onto it instead of sliding it off. It then drives the
// leader with its arm's impedance along that motion, and feels what the follower touches.
#pragma once

#include <vector>

#include "turner/control/controller_config.hpp"
#include "turner/robot/joints.hpp"
#include "turner/sil/kinematics.hpp"
#include "turner/sil/task_plan.hpp"

namespace turner::sil {

class JointTrajectory {
 public:
  explicit JointTrajectory(double sample_period_s, std::vector<PerJoint<double>> q);

  struct Sample {
    PerJoint<double> q, qd, qdd;
  };
  [[nodiscard]] Sample at(double t_s) const;
  [[nodiscard]] double duration_s() const { return period_ * static_cast<double>(q_.size() - 1); }
  [[nodiscard]] const PerJoint<double>& start() const { return q_.front(); }

 private:
  double period_;
  std::vector<PerJoint<double>> q_, qd_, qdd_;
};

// Joint angles θ3 and θ8 are held: θ3 at 0 (as the controller holds it), θ8 closed on the
// handle. tilt_gain scales the inertial tilt (1: exact compensation, 0: none).
inline constexpr double kGripperClosed_rad = 0.3;

// Throws std::runtime_error naming the time when the plan leaves the arm's reach.
JointTrajectory plan_joint_motion(const TaskPlan& plan, const BladeKinematics& kinematics, double tilt_gain);

// The leader motion that makes the follower move as planned: under eq. (4) the follower
// accelerates with the leader's lead e = θ_l − θ_f through K_p·e + K_d·ė, so an operator who
// wants the follower on the plan keeps the leader ahead of it, as a skilled operator leads
// the follower they watch. The lead solves K_d·ė + K_p·e = θ̈_plan: half the lead eq. (4)
// alone asks for, because the leader, held only by the hand's impedance, itself gives way to
// the coupling by about as much (measured: the larger lead overshoots the plan at T = 3 s).
// Only while the turner moves through free air (lifting and carrying): in contact the
// follower is held by what it touches, not by its inertia.
JointTrajectory leading_motion(const TaskPlan& plan, const JointTrajectory& follower_plan, const control::Gains& gains);

// What a practised hand expects to push along the motion, from its internal model of the arms:
// the feel of each joint (for its impedance) and the torque the motion takes (its
// feedforward). Under four-channel control (eqs. 3–4) the pair's common mode obeys
// 2J·θ̈ = −K_f·(τ_res,l + τ_res,f), and each observer counts as reaction torque what the
// nominal model J·θ̈ + m(θ, θ̇) does not explain; with the hand's torque in the leader's:
//   τ_hand = 2J·θ̈/K_f + Σ_arms (ID(θ, θ̇, θ̈) − J·θ̈ − m(θ, θ̇)).
class OperatorModel {
 public:
  OperatorModel(const JointTrajectory& motion, const BladeKinematics& kinematics,
                const control::ControllerConfig& config);
  struct Expectation {
    PerJoint<double> feel;         // effective inertia of each joint [kg·m²]
    PerJoint<double> feedforward;  // [N·m]
  };
  [[nodiscard]] Expectation at(double t_s) const;

 private:
  double period_;
  std::vector<Expectation> samples_;
};

struct HandImpedance {
  double natural_frequency_rad_s = 12.0;
  double damping_ratio = 0.8;
  // A person notices a position error that persists and leans against it: an integral
  // action with this time constant (the load of the turner on the wrist, say).
  double correction_time_s = 0.25;
  double minimum_stiffness_Nm_rad = 15;
};

class Operator {
 public:
  Operator(JointTrajectory motion, OperatorModel model, const HandImpedance& hand);
  // The hand's torques on the leader's joints at time t, given how the leader moves; called
  // once per physics step, in time order.
  PerJoint<double> torque(double t_s, const PerJoint<double>& q, const PerJoint<double>& qd);
  [[nodiscard]] const JointTrajectory& motion() const { return motion_; }

 private:
  JointTrajectory motion_;
  OperatorModel model_;
  HandImpedance hand_;
  PerJoint<double> integral_{};
  double last_t_s_ = 0.0;
};

}  // namespace turner::sil

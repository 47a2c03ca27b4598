#include "turner/control/four_channel_law.hpp"

namespace turner::control {
namespace {

// J_i/2·(K_p·(θ_l − θ_f) + K_d·(θ̇_l − θ̇_f)): the position channel shared by eqs. (3) and (4).
float position_channel(const Gains& g, const PerJoint<float>& inertia, const ArmResponse& l, const ArmResponse& f,
                       std::size_t i) {
  return 0.5f * inertia[i] * (g.kp[i] * (l.theta[i] - f.theta[i]) + g.kd[i] * (l.omega[i] - f.omega[i]));
}

// −K_f/2·(τ_f + τ_l): the force channel, the same in both equations.
float force_channel(const Gains& g, const ArmResponse& l, const ArmResponse& f, std::size_t i) {
  return -0.5f * g.kf[i] * (f.tau[i] + l.tau[i]);
}

// θ3 follows a fixed angle on each arm: J·(K_p·(θ_hold − θ3) − K_d·θ̇3).
float hold_theta3(const Gains& g, const PerJoint<float>& inertia, const ArmResponse& arm, float hold) {
  const std::size_t i = joint(3);
  return inertia[i] * (g.kp[i] * (hold - arm.theta[i]) - g.kd[i] * arm.omega[i]);
}

}  // namespace

BilateralReferences four_channel_references(const Gains& gains, const PerJoint<float>& leader_inertia,
                                            const PerJoint<float>& follower_inertia, const ArmResponse& leader,
                                            const ArmResponse& follower, float theta3_hold_rad) {
  BilateralReferences refs{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const float force = force_channel(gains, leader, follower, i);
    refs.leader[i] = -position_channel(gains, leader_inertia, leader, follower, i) + force;     // eq. (3)
    refs.follower[i] = position_channel(gains, follower_inertia, leader, follower, i) + force;  // eq. (4)
  }
  refs.leader[joint(3)] = hold_theta3(gains, leader_inertia, leader, theta3_hold_rad);
  refs.follower[joint(3)] = hold_theta3(gains, follower_inertia, follower, theta3_hold_rad);
  return refs;
}

PerJoint<float> follower_reference(const Gains& gains, const PerJoint<float>& inertia,
                                   const ArmResponse& leader_command, const ArmResponse& follower,
                                   float theta3_hold_rad) {
  PerJoint<float> ref{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    ref[i] = position_channel(gains, inertia, leader_command, follower, i) +
             force_channel(gains, leader_command, follower, i);  // eq. (4)
  }
  ref[joint(3)] = hold_theta3(gains, inertia, follower, theta3_hold_rad);
  return ref;
}

}  // namespace turner::control

// The identified per-joint dynamics of one arm, eqs. (9)–(16):
//   J_i·θ̈_i = τ_ref,i − τ_res,i − m_i(θ, θ̇)
// where m_i is the friction or gravity term of joint i. The plant model, the reaction-force
// observer (eqs. 18–25) and gravity compensation all use this one definition of m.
#pragma once

#include "turner/robot/crane_x7.hpp"
#include "turner/robot/joints.hpp"

namespace turner::control {

struct ArmModel {
  PerJoint<float> inertia;   // J_i [kg·m²]
  PerJoint<float> friction;  // D_i [N·m·s/rad], zero on θ2 and θ4
  crane_x7::GravityCoefficients gravity;
};

// m_i(θ, θ̇): D_i·θ̇_i on the friction joints, and on θ2, θ4 the gravity terms with the signs
// of eqs. (10) and (12): m_2 = M1·sin θ2 − M2·sin(θ2 + θ4), m_4 = −M3·sin(θ2 + θ4).
PerJoint<float> model_torque(const ArmModel& model, const PerJoint<float>& theta, const PerJoint<float>& omega);

inline constexpr ArmModel kLeaderModel = {crane_x7::kJ, crane_x7::kD, crane_x7::kLeaderGravity};
inline constexpr ArmModel kFollowerModel = {crane_x7::kJ, crane_x7::kD, crane_x7::kFollowerGravity};

}  // namespace turner::control

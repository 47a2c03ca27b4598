// The four-channel bilateral law, eqs. (3)–(4), which drives θ_l − θ_f → 0 (eq. 1) and
// τ_l + τ_f → 0 (eq. 2), with θ3 held by position control on both arms (Sec. IV-A).
//
// The outputs are torque references for DOB-compensated joints: with the disturbance
// estimate added to the motor command, each joint behaves as its nominal inertia, so
// J·(θ̈_l − θ̈_f) = −J·(K_p + K_d·s)(θ_l − θ_f) and J·(θ̈_l + θ̈_f) = −K_f·(τ_l + τ_f).
// The velocity term K_d·s acts on the pseudo-differentiated θ̇ of each arm.
#pragma once

#include "turner/control/arm_response.hpp"
#include "turner/control/controller_config.hpp"

namespace turner::control {

struct BilateralReferences {
  PerJoint<float> leader;
  PerJoint<float> follower;
};

// Eqs. (3) and (4) for both arms. The paper's arms share one J; each arm's own nominal
// inertia scales its own position channel here, which is the same thing when they agree.
BilateralReferences four_channel_references(const Gains& gains, const PerJoint<float>& leader_inertia,
                                            const PerJoint<float>& follower_inertia, const ArmResponse& leader,
                                            const ArmResponse& follower, float theta3_hold_rad);

// Eq. (4) alone: the follower's reference when the leader's response is a command (from the
// learned model in autonomous operation) rather than a second arm.
PerJoint<float> follower_reference(const Gains& gains, const PerJoint<float>& inertia,
                                   const ArmResponse& leader_command, const ArmResponse& follower,
                                   float theta3_hold_rad);

}  // namespace turner::control

// θ^res, θ̇^res and τ^res of one arm (Sec. III-B): what the bilateral law acts on, what is
// recorded in demonstrations, and what the learned model consumes and predicts.
#pragma once

#include "turner/robot/joints.hpp"

namespace turner::control {

struct ArmResponse {
  PerJoint<float> theta{};  // [rad]
  PerJoint<float> omega{};  // [rad/s]
  PerJoint<float> tau{};    // reaction torque τ^res [N·m]
};

}  // namespace turner::control

// The teleoperation exercise run on the bilateral rig by the host tool, the tests and the
// on-target checks: from a posture where θ2 and θ4 carry gravity, the operator's hand takes
// the leader's θ1 past a wall that stops the follower, and sweeps θ6 freely, within
// approach_s (a smoothstep, as a hand starts and stops), then keeps pushing.
#pragma once

#include "turner/plant/bilateral_rig.hpp"

namespace turner::plant {

struct TeleopScenario {
  float wall_rad = 0.25f;        // where the follower's θ1 meets the wall
  float wall_stiffness = 40.0f;  // [N·m/rad]
  float hand_stiffness = 5.0f;   // the operator's arm impedance [N·m/rad]
  float hand_target_rad = 0.5f;  // where the hand tries to take θ1
  float approach_s = 1.0f;

  static constexpr PerJoint<float> kStart = {0.0f, 0.3f, 0.0f, -1.2f, 0.0f, 0.4f, 0.0f, 0.3f};
  static constexpr float kSweep6_rad = 0.4f;

  [[nodiscard]] Hand hand() const {
    Hand h{};
    h.stiffness.fill(hand_stiffness);
    h.damping.fill(0.3f);
    return h;
  }

  [[nodiscard]] Wall wall() const { return Wall{0, wall_rad, wall_stiffness, 0.2f}; }

  [[nodiscard]] PerJoint<float> hand_target(float t) const {
    const float u = t >= approach_s ? 1.0f : t / approach_s;
    const float s = u * u * (3.0f - 2.0f * u);
    PerJoint<float> q = kStart;
    q[0] = hand_target_rad * s;
    q[5] = kStart[5] + kSweep6_rad * s;
    return q;
  }

  // Where a perfectly transparent pair stops the hand: K_h·(target − θ) = K_w·(θ − wall).
  [[nodiscard]] float transparent_theta1() const {
    return (hand_stiffness * hand_target_rad + wall_stiffness * wall_rad) / (hand_stiffness + wall_stiffness);
  }
};

}  // namespace turner::plant

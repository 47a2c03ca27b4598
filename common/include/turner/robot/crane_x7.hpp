// The CRANE-X7 numbers the controller is configured with: the gains of Table I, the
// identified dynamics of Table II, the cut-off frequencies of Sec. III-C, and the servo and
// joint limits of the published hardware (DESIGN.md §3).
#pragma once

#include "turner/robot/joints.hpp"

namespace turner::crane_x7 {

inline constexpr float kControlPeriod_s = 0.002f;    // 500 Hz, Sec. IV-A
inline constexpr float kInferencePeriod_s = 0.020f;  // Sec. IV-C

// Table I: the same gains on leader and follower.
inline constexpr PerJoint<float> kKp = {256.0f, 196.0f, 961.0f, 225.0f, 289.0f, 324.0f, 144.0f, 324.0f};
inline constexpr PerJoint<float> kKd = {32.0f, 28.0f, 62.0f, 30.0f, 34.0f, 36.0f, 24.0f, 36.0f};
inline constexpr PerJoint<float> kKf = {0.70f, 0.70f, 1.00f, 0.75f, 0.80f, 1.00f, 0.80f, 1.00f};

// Table II: nominal inertia J [kg·m²] per joint.
inline constexpr PerJoint<float> kJ = {0.012f, 0.113f, 0.012f, 0.040f, 0.006f, 0.007f, 0.006f, 0.007f};

// Table II: viscous friction D [N·m·s/rad]. The paper identifies D1…D6 for θ1, θ3, θ5, θ6,
// θ7, θ8 (eqs. 9–16); θ2 and θ4 carry gravity terms instead and have no friction term.
inline constexpr PerJoint<float> kD = {0.050f, 0.0f, 0.242f, 0.0f, 0.040f, 0.039f, 0.050f, 0.021f};

// Table II: gravity coefficients of eqs. (10) and (12) [N·m]. M1, M2 act on θ2 and M3 on θ4.
// The follower's are larger because it carries the turner.
struct GravityCoefficients {
  float m1;
  float m2;
  float m3;
};
inline constexpr GravityCoefficients kLeaderGravity = {2.094f, 1.151f, 1.183f};
inline constexpr GravityCoefficients kFollowerGravity = {2.294f, 1.451f, 1.483f};

// Sec. III-C: pseudo-differentiation (and observer) cut-off g [rad/s], 15 for θ1 and θ2,
// 20 for the others.
inline constexpr PerJoint<float> kCutoff_rad_s = {15.0f, 15.0f, 20.0f, 20.0f, 20.0f, 20.0f, 20.0f, 20.0f};

// Servo stall torques at 12 V: θ2 is an XM540-W270, the rest XM430-W350 [N·m].
inline constexpr PerJoint<float> kStallTorque = {4.1f, 10.6f, 4.1f, 4.1f, 4.1f, 4.1f, 4.1f, 4.1f};

// No-load speeds at 12 V: XM540-W270 30 rpm, XM430-W350 46 rpm [rad/s]: where the servo's
// torque–speed line reaches zero, and the velocity limit beyond which the controller reports
// a fault.
inline constexpr float kXm540NoLoad_rad_s = 30.0f * 2.0f * 3.14159265f / 60.0f;
inline constexpr float kXm430NoLoad_rad_s = 46.0f * 2.0f * 3.14159265f / 60.0f;
inline constexpr PerJoint<float> kNoLoadSpeed_rad_s = {kXm430NoLoad_rad_s, kXm540NoLoad_rad_s, kXm430NoLoad_rad_s,
                                                       kXm430NoLoad_rad_s, kXm430NoLoad_rad_s, kXm430NoLoad_rad_s,
                                                       kXm430NoLoad_rad_s, kXm430NoLoad_rad_s};
inline constexpr PerJoint<float> kVelocityLimit_rad_s = kNoLoadSpeed_rad_s;

// Joint ranges of the URDF [rad]: ±157°, ±90°, ±157°, −159°…0°, ±157°, ±90°, ±167°, gripper −5°…90°.
inline constexpr float kDeg = 3.14159265f / 180.0f;
inline constexpr PerJoint<float> kAngleMin_rad = {-157.0f * kDeg, -90.0f * kDeg, -157.0f * kDeg, -159.0f * kDeg,
                                                  -157.0f * kDeg, -90.0f * kDeg, -167.0f * kDeg, -5.0f * kDeg};
inline constexpr PerJoint<float> kAngleMax_rad = {157.0f * kDeg, 90.0f * kDeg, 157.0f * kDeg, 0.0f,
                                                  157.0f * kDeg, 90.0f * kDeg, 167.0f * kDeg, 90.0f * kDeg};

}  // namespace turner::crane_x7

// Forward and inverse kinematics of the follower's turner blade, computed on the MuJoCo
// model itself (so they agree with the simulated arm exactly). θ3 is held at its hold angle
// as in the controller, leaving six joints for the blade's six-dimensional pose.
#pragma once

#include <array>
#include <optional>

#include "turner/robot/joints.hpp"

struct mjModel_;
struct mjData_;

namespace turner::sil {

using Vec3 = std::array<double, 3>;
// Rotation as columns: the blade's length axis (forward), width axis, normal.
using Rotation = std::array<Vec3, 3>;

struct BladePose {
  Vec3 position;
  Rotation axes;
};

// A blade pose from the direction its length points in (horizontal, any yaw) and its pitch
// (tip up positive) and roll (about its length, toward its left edge positive).
BladePose blade_pose(const Vec3& position, double yaw_rad, double pitch_rad, double roll_rad);

class BladeKinematics {
 public:
  // Works on its own copies of the world's model (the follower) and the leader's, with
  // contacts disabled: the arms' free-space motion.
  BladeKinematics(const mjModel_* world_model, const mjModel_* leader_model);
  ~BladeKinematics();
  BladeKinematics(const BladeKinematics&) = delete;
  BladeKinematics& operator=(const BladeKinematics&) = delete;

  // Back to the state its copies were made in: a trial planned after reset() cannot depend
  // on what was planned before it (the search warm-starts from whatever its data holds).
  void reset();

  [[nodiscard]] BladePose forward(const PerJoint<double>& q) const;

  // Joint angles that put the blade at the target, starting the search from seed; nothing
  // when the target is out of reach or beyond a joint limit (residual above 1 mm / 0.01 rad).
  [[nodiscard]] std::optional<PerJoint<double>> inverse(const BladePose& target, const PerJoint<double>& seed) const;

  // Diagonal of the joint-space inertia of leader plus follower, both at q [kg·m²]: how heavy
  // each joint of the pair is to move.
  [[nodiscard]] PerJoint<double> pair_inertia(const PerJoint<double>& q) const;

  // Rigid-body inverse dynamics of each arm moving along (q, q̇, q̈) in free space, joint
  // damping included: the torques that motion takes, for the leader and for the follower
  // (which carries the turner).
  struct PairTorques {
    PerJoint<double> leader, follower;
  };
  [[nodiscard]] PairTorques inverse_dynamics(const PerJoint<double>& q, const PerJoint<double>& qd,
                                             const PerJoint<double>& qdd) const;

 private:
  mjModel_* model_;
  mjData_* data_;
  mjModel_* leader_model_;
  mjData_* leader_data_;
  int twin_qpos_ = 0;
  int twin_dof_ = 0;
  int leader_twin_qpos_ = 0;
  int leader_twin_dof_ = 0;
  PerJoint<int> qpos_{};
  PerJoint<int> dof_{};
  PerJoint<int> leader_qpos_{};
  PerJoint<int> leader_dof_{};
  PerJoint<double> lower_{};
  PerJoint<double> upper_{};
  int site_ = 0;
};

}  // namespace turner::sil

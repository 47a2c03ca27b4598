#include "turner/sil/kinematics.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <string>

#include "turner/sil/mjcf.hpp"

namespace turner::sil {
namespace {

// The joints the solver moves: all of the arm but θ3 (held) and the gripper.
constexpr std::array<std::size_t, 6> kSolved = {0, 1, 3, 4, 5, 6};

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
  // Rodrigues' formula for a unit axis.
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const Vec3 k_cross_v = cross(axis, v);
  const double k_dot_v = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
  Vec3 out{};
  for (std::size_t i = 0; i < 3; ++i) out[i] = v[i] * c + k_cross_v[i] * s + axis[i] * k_dot_v * (1 - c);
  return out;
}

}  // namespace

BladePose blade_pose(const Vec3& position, double yaw_rad, double pitch_rad, double roll_rad) {
  Vec3 length = {std::cos(yaw_rad), std::sin(yaw_rad), 0.0};
  Vec3 width = {-std::sin(yaw_rad), std::cos(yaw_rad), 0.0};
  Vec3 normal = {0.0, 0.0, 1.0};
  // Pitch about the width axis (tip up for positive pitch), then roll about the new length.
  length = rotate(length, width, -pitch_rad);
  normal = rotate(normal, width, -pitch_rad);
  width = rotate(width, length, roll_rad);
  normal = rotate(normal, length, roll_rad);
  return {position, {length, width, normal}};
}

BladeKinematics::BladeKinematics(const mjModel_* world_model, const mjModel_* leader_model)
    : model_(mj_copyModel(nullptr, world_model)),
      data_(mj_makeData(model_)),
      leader_model_(mj_copyModel(nullptr, leader_model)),
      leader_data_(mj_makeData(leader_model_)) {
  model_->opt.disableflags |= mjDSBL_CONTACT;
  leader_model_->opt.disableflags |= mjDSBL_CONTACT;
  auto joint_id = [](const mjModel* m, const std::string& name) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw std::runtime_error("SIL model has no " + name);
    return j;
  };
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const int j = joint_id(model_, std::string(mjcf_names::kFollowerPrefix) + "joint" + std::to_string(i + 1));
    qpos_[i] = model_->jnt_qposadr[j];
    dof_[i] = model_->jnt_dofadr[j];
    lower_[i] = model_->jnt_range[2 * j];
    upper_[i] = model_->jnt_range[2 * j + 1];
    const int l = joint_id(leader_model_, std::string(mjcf_names::kLeaderPrefix) + "joint" + std::to_string(i + 1));
    leader_qpos_[i] = leader_model_->jnt_qposadr[l];
    leader_dof_[i] = leader_model_->jnt_dofadr[l];
  }
  const int twin = joint_id(model_, "follower_finger_b");
  const int leader_twin = joint_id(leader_model_, "leader_finger_b");
  twin_qpos_ = model_->jnt_qposadr[twin];
  twin_dof_ = model_->jnt_dofadr[twin];
  leader_twin_qpos_ = leader_model_->jnt_qposadr[leader_twin];
  leader_twin_dof_ = leader_model_->jnt_dofadr[leader_twin];
  site_ = mj_name2id(model_, mjOBJ_SITE, mjcf_names::kBladeSite);
  if (site_ < 0) throw std::runtime_error("SIL model has no blade site");
}

void BladeKinematics::reset() {
  mj_resetData(model_, data_);
  mj_resetData(leader_model_, leader_data_);
}

BladeKinematics::~BladeKinematics() {
  mj_deleteData(leader_data_);
  mj_deleteModel(leader_model_);
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

BladeKinematics::PairTorques BladeKinematics::inverse_dynamics(const PerJoint<double>& q, const PerJoint<double>& qd,
                                                               const PerJoint<double>& qdd) const {
  // Only the arms' joints are set: the object's coordinates stay at rest where the model
  // put them (zeroing the whole of mjData each call would cost more than the dynamics).
  struct Arm {
    mjData* data;
    const PerJoint<int>& qpos;
    const PerJoint<int>& dof;
    int twin_qpos, twin_dof;
  };
  for (const Arm& a : {Arm{data_, qpos_, dof_, twin_qpos_, twin_dof_},
                       Arm{leader_data_, leader_qpos_, leader_dof_, leader_twin_qpos_, leader_twin_dof_}}) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      a.data->qpos[a.qpos[i]] = q[i];
      a.data->qvel[a.dof[i]] = qd[i];
      a.data->qacc[a.dof[i]] = qdd[i];
    }
    // The gripper's twin finger moves as its equality constraint says.
    a.data->qpos[a.twin_qpos] = -q[joint(8)];
    a.data->qvel[a.twin_dof] = -qd[joint(8)];
    a.data->qacc[a.twin_dof] = -qdd[joint(8)];
  }
  mj_inverse(model_, data_);
  mj_inverse(leader_model_, leader_data_);
  PairTorques t{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    t.follower[i] = data_->qfrc_inverse[dof_[i]];
    t.leader[i] = leader_data_->qfrc_inverse[leader_dof_[i]];
  }
  return t;
}

PerJoint<double> BladeKinematics::pair_inertia(const PerJoint<double>& q) const {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    data_->qpos[qpos_[i]] = q[i];
    leader_data_->qpos[leader_qpos_[i]] = q[i];
  }
  for (const auto& [m, d] : {std::pair{model_, data_}, std::pair{leader_model_, leader_data_}}) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
  }
  PerJoint<double> m{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    m[i] = data_->qM[model_->dof_Madr[dof_[i]]] + leader_data_->qM[leader_model_->dof_Madr[leader_dof_[i]]];
  }
  return m;
}

BladePose BladeKinematics::forward(const PerJoint<double>& q) const {
  for (std::size_t i = 0; i < kJointCount; ++i) data_->qpos[qpos_[i]] = q[i];
  mj_kinematics(model_, data_);
  BladePose p{};
  const double* x = data_->site_xpos + 3 * site_;
  const double* r = data_->site_xmat + 9 * site_;  // row-major
  p.position = {x[0], x[1], x[2]};
  for (std::size_t c = 0; c < 3; ++c) p.axes[c] = {r[c], r[3 + c], r[6 + c]};
  return p;
}

std::optional<PerJoint<double>> BladeKinematics::inverse(const BladePose& target, const PerJoint<double>& seed) const {
  PerJoint<double> q = seed;
  // MuJoCo writes Jacobians row-major.
  using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  Jacobian jp(3, model_->nv);
  Jacobian jr(3, model_->nv);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const BladePose now = forward(q);
    Eigen::Matrix<double, 6, 1> error;
    for (std::size_t k = 0; k < 3; ++k) error(static_cast<int>(k)) = target.position[k] - now.position[k];
    // Orientation error: half the sum of the axis cross products (small-angle rotation vector).
    Vec3 rotation{};
    for (std::size_t c = 0; c < 3; ++c) {
      const Vec3 e = cross(now.axes[c], target.axes[c]);
      for (std::size_t k = 0; k < 3; ++k) rotation[k] += 0.5 * e[k];
    }
    for (std::size_t k = 0; k < 3; ++k) error(3 + static_cast<int>(k)) = rotation[k];
    if (error.head<3>().norm() < 1e-5 && error.tail<3>().norm() < 1e-4) return q;

    mj_comPos(model_, data_);
    mj_jacSite(model_, data_, jp.data(), jr.data(), site_);
    Eigen::Matrix<double, 6, 6> jacobian;
    for (std::size_t c = 0; c < kSolved.size(); ++c) {
      const int dof = dof_[kSolved[c]];
      jacobian.block<3, 1>(0, static_cast<int>(c)) = jp.col(dof);
      jacobian.block<3, 1>(3, static_cast<int>(c)) = jr.col(dof);
    }
    // Damped least squares, the damping weighted toward θ5 and θ7: near θ6 = 0 their axes
    // align (the wrist singularity) and an unweighted solver spins them against each other,
    // flipping the wrist between solution families from one sample of a path to the next.
    constexpr double kDamping = 0.02;
    Eigen::Matrix<double, 6, 1> weights;
    weights << 1.0, 1.0, 1.0, 8.0, 1.0, 8.0;
    const Eigen::Matrix<double, 6, 6> damping = (kDamping * weights).cwiseAbs2().asDiagonal();
    Eigen::Matrix<double, 6, 1> step =
        (jacobian.transpose() * jacobian + damping).ldlt().solve(jacobian.transpose() * error);
    // Far from the target the linearisation is poor: limit each step to 0.2 rad per joint.
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.2) step *= 0.2 / largest;
    for (std::size_t c = 0; c < kSolved.size(); ++c) {
      const std::size_t i = kSolved[c];
      q[i] = std::clamp(q[i] + step(static_cast<int>(c)), lower_[i], upper_[i]);
    }
  }
  const BladePose reached = forward(q);
  double position_error = 0.0;
  for (std::size_t k = 0; k < 3; ++k) position_error += std::pow(target.position[k] - reached.position[k], 2);
  double angle_error = 0.0;
  for (std::size_t c = 0; c < 3; ++c) {
    const Vec3 e = cross(reached.axes[c], target.axes[c]);
    angle_error = std::max(angle_error, std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]));
  }
  if (std::sqrt(position_error) < 1e-3 && angle_error < 1e-2) return q;
  return std::nullopt;
}

}  // namespace turner::sil

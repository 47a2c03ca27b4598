#include "turner/sil/sil_config.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "turner/sil/mjcf.hpp"

namespace turner::sil {

namespace {

// The wrist pitch θ6 with which the arm holds the turner level over the plate and the tray.
constexpr double kWristPitch_rad = -0.8;

}  // namespace

GravityFit identify_gravity(const World& world, ArmSide arm) {
  const mjModel* m = world.model(arm);
  mjData* d = mj_makeData(m);
  const std::string prefix = arm == ArmSide::leader ? mjcf_names::kLeaderPrefix : mjcf_names::kFollowerPrefix;
  auto dof = [&](int n) {
    return m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, (prefix + "joint" + std::to_string(n)).c_str())];
  };
  auto qadr = [&](int n) {
    return m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, (prefix + "joint" + std::to_string(n)).c_str())];
  };
  // Poses over the working range of θ2 and θ4, the wrist in its working posture; at rest the
  // bias force is the gravity load m(θ) of eqs. (10) and (12).
  std::vector<std::array<double, 3>> rows2, rows4;  // features…, load
  for (double t2 = -0.8; t2 <= 0.61; t2 += 0.1) {
    for (double t4 = -2.7; t4 <= -0.49; t4 += 0.1) {
      mj_resetData(m, d);
      d->qpos[qadr(2)] = t2;
      d->qpos[qadr(4)] = t4;
      d->qpos[qadr(6)] = kWristPitch_rad;
      mj_forward(m, d);
      rows2.push_back({std::sin(t2), -std::sin(t2 + t4), d->qfrc_bias[dof(2)]});
      rows4.push_back({-std::sin(t2 + t4), 0.0, d->qfrc_bias[dof(4)]});
    }
  }
  mj_deleteData(d);
  const auto n = static_cast<Eigen::Index>(rows2.size());
  Eigen::MatrixXd a2(n, 2);
  Eigen::VectorXd b2(n);
  Eigen::VectorXd a4(n);
  Eigen::VectorXd b4(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& r2 = rows2[static_cast<std::size_t>(k)];
    const auto& r4 = rows4[static_cast<std::size_t>(k)];
    a2(k, 0) = r2[0];
    a2(k, 1) = r2[1];
    b2(k) = r2[2];
    a4(k) = r4[0];
    b4(k) = r4[2];
  }
  const Eigen::Vector2d m12 = a2.colPivHouseholderQr().solve(b2);
  const double m3 = a4.dot(b4) / a4.dot(a4);
  const double residual =
      std::sqrt(((a2 * m12 - b2).squaredNorm() + (a4 * m3 - b4).squaredNorm()) / (2.0 * static_cast<double>(n)));
  return {{static_cast<float>(m12(0)), static_cast<float>(m12(1)), static_cast<float>(m3)}, residual};
}

PerJoint<float> identify_inertia(const World& world, ArmSide arm) {
  const mjModel* m = world.model(arm);
  mjData* d = mj_makeData(m);
  const std::string prefix = arm == ArmSide::leader ? mjcf_names::kLeaderPrefix : mjcf_names::kFollowerPrefix;
  PerJoint<int> qadr{}, dof{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, (prefix + "joint" + std::to_string(i + 1)).c_str());
    qadr[i] = m->jnt_qposadr[j];
    dof[i] = m->jnt_dofadr[j];
  }
  PerJoint<double> sum{};
  int poses = 0;
  // The postures of the task: shoulder and elbow over their working range, the wrist pitched
  // as it holds the turner over the plate and the tray.
  for (double t2 = -0.7; t2 <= 0.11; t2 += 0.2) {
    for (double t4 = -2.4; t4 <= -1.39; t4 += 0.25) {
      for (double t6 = -1.4; t6 <= -0.49; t6 += 0.3) {
        mj_resetData(m, d);
        d->qpos[qadr[1]] = t2;
        d->qpos[qadr[3]] = t4;
        d->qpos[qadr[5]] = t6;
        mj_kinematics(m, d);
        mj_comPos(m, d);
        mj_crb(m, d);
        for (std::size_t i = 0; i < kJointCount; ++i) sum[i] += d->qM[m->dof_Madr[dof[i]]];
        ++poses;
      }
    }
  }
  mj_deleteData(d);
  PerJoint<float> j{};
  for (std::size_t i = 0; i < kJointCount; ++i) j[i] = static_cast<float>(sum[i] / poses);
  return j;
}

control::ControllerConfig sil_controller_config(const World& world) {
  control::ControllerConfig c = control::paper_config();
  c.leader.inertia = identify_inertia(world, ArmSide::leader);
  c.follower.inertia = identify_inertia(world, ArmSide::follower);
  c.leader.gravity = identify_gravity(world, ArmSide::leader).coefficients;
  c.follower.gravity = identify_gravity(world, ArmSide::follower).coefficients;
  return c;
}

}  // namespace turner::sil

#include "turner/sil/world.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "turner/sil/contact_filter.hpp"
#include "turner/sil/mjcf.hpp"

namespace turner::sil {
namespace {

int require_id(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("SIL world model has no " + name);
  return id;
}

const char* prefix(ArmSide arm) {
  return arm == ArmSide::leader ? mjcf_names::kLeaderPrefix : mjcf_names::kFollowerPrefix;
}

}  // namespace

World::World(const ObjectSpec& object)
    : object_(object),
      model_(load_mjcf(world_mjcf(object))),
      data_(mj_makeData(model_)),
      leader_model_(load_mjcf(leader_mjcf())),
      leader_data_(mj_makeData(leader_model_)) {
  install_contact_filter();
  for (const ArmSide arm : {ArmSide::leader, ArmSide::follower}) {
    const int a = static_cast<int>(arm);
    const mjModel* m = model(arm);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const std::string joint = std::string(prefix(arm)) + "joint" + std::to_string(i + 1);
      const int j = require_id(m, mjOBJ_JOINT, joint);
      qpos_[a][i] = m->jnt_qposadr[j];
      dof_[a][i] = m->jnt_dofadr[j];
      actuator_[a][i] = require_id(m, mjOBJ_ACTUATOR, std::string(prefix(arm)) + "motor" + std::to_string(i + 1));
    }
  }
  object_qpos_ = model_->jnt_qposadr[require_id(model_, mjOBJ_JOINT, mjcf_names::kObjectBody)];
  object_body_ = require_id(model_, mjOBJ_BODY, mjcf_names::kObjectBody);
  tray_body_ = require_id(model_, mjOBJ_BODY, mjcf_names::kTrayBody);
  blade_site_ = require_id(model_, mjOBJ_SITE, mjcf_names::kBladeSite);
  blade_body_ = model_->site_bodyid[blade_site_];
  // Positions of everything, cameras included, are valid from the start.
  mj_forward(model_, data_);
  mj_forward(leader_model_, leader_data_);
}

World::~World() {
  mj_deleteData(leader_data_);
  mj_deleteModel(leader_model_);
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void World::reset(const PerJoint<double>& leader, const PerJoint<double>& follower, PlanarPosition object,
                  double object_yaw_rad) {
  if (!on_plate(object, object_.radius_m)) {
    throw std::invalid_argument("object position (" + std::to_string(object.x_m) + ", " + std::to_string(object.y_m) +
                                ") m is off the hot plate: its centre must lie within ±" +
                                std::to_string(HotPlate::kHalfX_m - object_.radius_m - 0.005) + " m in x and ±" +
                                std::to_string(HotPlate::kHalfY_m - object_.radius_m - 0.005) + " m in y of (" +
                                std::to_string(HotPlate::kCenterX_m) + ", " + std::to_string(HotPlate::kCenterY_m) +
                                ")");
  }
  for (const ArmSide arm : {ArmSide::leader, ArmSide::follower}) {
    mjModel* m = model(arm);
    mjData* d = data(arm);
    mj_resetData(m, d);
    const PerJoint<double>& angles = arm == ArmSide::leader ? leader : follower;
    for (std::size_t i = 0; i < kJointCount; ++i) d->qpos[qpos_[static_cast<int>(arm)][i]] = angles[i];
    // The twin finger starts where its equality constraint puts it.
    const int twin = require_id(m, mjOBJ_JOINT, std::string(prefix(arm)) + "finger_b");
    d->qpos[m->jnt_qposadr[twin]] = -angles[joint(8)];
  }
  const double lowest =
      object_.kind == ObjectKind::hamburger_steak ? 0.004 : (object_.kind == ObjectKind::fried_egg ? 0.002 : 0.0025);
  double* q = data_->qpos + object_qpos_;
  q[0] = object.x_m;
  q[1] = object.y_m;
  q[2] = HotPlate::kSurfaceZ_m + lowest;
  q[3] = std::cos(object_yaw_rad / 2);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(object_yaw_rad / 2);
  mj_forward(model_, data_);
  mj_forward(leader_model_, leader_data_);
  leader_present_ = true;
}

void World::step(const PerJoint<double>& leader_torque, const PerJoint<double>& follower_torque,
                 const PerJoint<double>& hand_torque) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    leader_data_->ctrl[actuator_[0][i]] = leader_torque[i];
    leader_data_->qfrc_applied[dof_[0][i]] = hand_torque[i];
    data_->ctrl[actuator_[1][i]] = follower_torque[i];
  }
  if (leader_present_) mj_step(leader_model_, leader_data_);
  mj_step(model_, data_);
}

double World::time() const { return data_->time; }

bool World::unstable() const {
  return data_->warning[mjWARN_BADQACC].number > 0 || leader_data_->warning[mjWARN_BADQACC].number > 0;
}

PerJoint<double> World::angles(ArmSide arm) const {
  PerJoint<double> q{};
  for (std::size_t i = 0; i < kJointCount; ++i) q[i] = data(arm)->qpos[qpos_[static_cast<int>(arm)][i]];
  return q;
}

PerJoint<double> World::velocities(ArmSide arm) const {
  PerJoint<double> v{};
  for (std::size_t i = 0; i < kJointCount; ++i) v[i] = data(arm)->qvel[dof_[static_cast<int>(arm)][i]];
  return v;
}

ObjectPose World::object_pose() const {
  const double* q = data_->qpos + object_qpos_;
  return {q[0], q[1], q[2], q[3], q[4], q[5], q[6]};
}

bool World::touching(int body_a, int body_b) const {
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    const int b1 = model_->geom_bodyid[con.geom1];
    const int b2 = model_->geom_bodyid[con.geom2];
    if (((b1 == body_a && b2 == body_b) || (b2 == body_a && b1 == body_b)) && con.dist <= 0.0) return true;
  }
  return false;
}

bool World::object_touches_tray() const { return touching(object_body_, tray_body_); }

bool World::turner_touches_tray() const { return touching(blade_body_, tray_body_); }

bool World::object_rests_on_tray() const {
  // Resting on the tray: the tray carries (nearly) all of the object's weight, the object is
  // still, and it lies flat in the tray (its centre over the floor, low, its face within
  // kMaxRestingTilt_rad of level). A blade that still
  // touches the object's edge does not make it "not on the tray"; one that still holds part
  // of it up does, as does the hot plate's rim, and so does balancing on the tray's lip.
  double tray_support = 0.0, other_support = 0.0;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& con = data_->contact[c];
    const int b1 = model_->geom_bodyid[con.geom1];
    const int b2 = model_->geom_bodyid[con.geom2];
    const int other = b1 == object_body_ ? b2 : (b2 == object_body_ ? b1 : -1);
    if (other < 0 || con.dist > 0.0) continue;
    mjtNum f[6];
    mj_contactForce(model_, data_, c, f);
    // The normal force's vertical part: the frame's first row is the contact normal.
    const double lift = std::abs(f[0] * con.frame[2]);
    (other == tray_body_ ? tray_support : other_support) += lift;
  }
  const double weight = model_->body_subtreemass[object_body_] * std::abs(model_->opt.gravity[2]);
  const double* v = data_->qvel + model_->jnt_dofadr[model_->body_jntadr[object_body_]];
  const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const ObjectPose p = object_pose();
  const bool in_tray = over_tray(p.x_m, p.y_m) && p.z_m < Tray::kSurfaceZ_m + kInTrayHeight_m;
  // The object's own z axis (its face normal) against the vertical, either way up: a
  // pancake flipped over by a fast put lies on the tray as well.
  const double normal_z = 1.0 - 2.0 * (p.qx * p.qx + p.qy * p.qy);
  const bool flat = std::abs(normal_z) >= std::cos(kMaxRestingTilt_rad);

  return tray_support >= kTraySupportShare * weight && other_support <= (1.0 - kTraySupportShare) * weight &&
         speed < 0.01 && in_tray && flat;
}

World::Frame World::blade_frame() const {
  Frame f{};
  for (int k = 0; k < 3; ++k) f.position[static_cast<std::size_t>(k)] = data_->site_xpos[3 * blade_site_ + k];
  for (int k = 0; k < 9; ++k) f.rotation[static_cast<std::size_t>(k)] = data_->site_xmat[9 * blade_site_ + k];
  return f;
}

}  // namespace turner::sil

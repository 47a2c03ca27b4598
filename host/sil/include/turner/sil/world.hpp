// The MuJoCo world of the SIL plant: both arms, the scene and one object, stepped at 2 ms.
// The leader, which touches nothing, is a model of its own, stepped alongside (mjcf.hpp).
// Joint torques go in as motor commands; the operator's hand acts on the leader's joints as
// applied generalised forces. Everything read here is ground truth; what the firmware sees
// passes through the servo model (servo.hpp).
#pragma once

#include <memory>
#include <optional>

#include "turner/robot/joints.hpp"
#include "turner/sil/scene.hpp"

struct mjModel_;
struct mjData_;

namespace turner::sil {

enum class ArmSide : int { leader, follower };

struct ObjectPose {
  double x_m, y_m, z_m;
  double qw, qx, qy, qz;
};

class World {
 public:
  // Throws std::runtime_error with MuJoCo's message if the model does not load.
  explicit World(const ObjectSpec& object);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  static constexpr double kTimestep_s = 0.002;

  // Both arms at rest at the given angles, the object resting on the plate at (x, y) turned
  // by yaw. Throws std::invalid_argument when the object would not lie on the plate.
  void reset(const PerJoint<double>& leader, const PerJoint<double>& follower, PlanarPosition object,
             double object_yaw_rad);

  // Autonomous operation runs without the leader arm (Sec. IV-B): from now until the next
  // reset its model is not stepped and its angles stay where the reset put them.
  void remove_leader() { leader_present_ = false; }

  // One physics step under motor torques (clamped to the servos' stall torques by the model)
  // and the operator's hand torques on the leader.
  void step(const PerJoint<double>& leader_torque, const PerJoint<double>& follower_torque,
            const PerJoint<double>& hand_torque);

  [[nodiscard]] double time() const;
  [[nodiscard]] PerJoint<double> angles(ArmSide arm) const;
  [[nodiscard]] PerJoint<double> velocities(ArmSide arm) const;
  [[nodiscard]] ObjectPose object_pose() const;
  // MuJoCo met a non-finite or huge acceleration since the last reset and restarted the
  // simulation: what followed is not physics.
  [[nodiscard]] bool unstable() const;
  [[nodiscard]] const ObjectSpec& object() const { return object_; }

  // Ground truth for the paper's measurements: whether the object touches the tray now, and
  // whether it rests on it (the tray carrying kTraySupportShare of its weight, nearly still).
  [[nodiscard]] bool object_touches_tray() const;
  [[nodiscard]] bool turner_touches_tray() const;
  [[nodiscard]] bool object_rests_on_tray() const;
  // The share of the object's weight the tray must carry for it to rest there.
  static constexpr double kTraySupportShare = 0.9;
  // How high the object's centre may be above the tray's floor when it lies in the tray: the
  // thickest object (2 cm) leaning on the 12 mm lip.
  static constexpr double kInTrayHeight_m = 0.025;
  // How far from level an object lying in the tray may be: resting on the floor and the
  // 12 mm lip tilts a pancake by at most 8°; propped against something it is more.
  static constexpr double kMaxRestingTilt_rad = 15.0 * 3.14159265358979 / 180.0;

  // Position and orientation (3×3, row-major, columns = blade length, width, normal) of the
  // turner blade's centre.
  struct Frame {
    std::array<double, 3> position;
    std::array<double, 9> rotation;
  };
  [[nodiscard]] Frame blade_frame() const;

  // The model and data holding an arm: the world's (follower, scene, object, cameras) or
  // the leader's.
  mjModel_* model(ArmSide arm = ArmSide::follower) const { return arm == ArmSide::leader ? leader_model_ : model_; }
  mjData_* data(ArmSide arm = ArmSide::follower) const { return arm == ArmSide::leader ? leader_data_ : data_; }

 private:
  [[nodiscard]] bool touching(int body_a, int body_b) const;

  ObjectSpec object_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  mjModel_* leader_model_ = nullptr;
  mjData_* leader_data_ = nullptr;
  bool leader_present_ = true;
  PerJoint<int> qpos_[2]{};  // qpos address of each joint, per arm, in that arm's model
  PerJoint<int> dof_[2]{};
  PerJoint<int> actuator_[2]{};
  int object_qpos_ = 0;
  int object_body_ = 0;
  int tray_body_ = 0;
  int blade_site_ = 0;
  int blade_body_ = 0;
};

}  // namespace turner::sil

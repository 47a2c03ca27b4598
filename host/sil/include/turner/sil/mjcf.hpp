// The MuJoCo models of the SIL world, written from the CRANE-X7's published kinematic and
// inertial numbers with primitive geoms (its meshes are under a non-commercial licence):
// the world (the follower arm holding the turner, the hot plate, the tray, the two cameras
// and one object) and, in a model of its own, the leader arm, which touches nothing. Kept
// apart, the contact solver's system spans the follower and the object alone instead of
// both arms: its cost grows with the square of the degrees of freedom.
#pragma once

#include <string>

#include "turner/sil/scene.hpp"

struct mjModel_;

namespace turner::sil {

// Names shared between the model and the code that reads it.
namespace mjcf_names {
inline constexpr const char* kLeaderPrefix = "leader_";
inline constexpr const char* kFollowerPrefix = "follower_";
inline constexpr const char* kBladeSite = "follower_blade";
inline constexpr const char* kObjectBody = "object";
inline constexpr const char* kTrayBody = "tray";
inline constexpr const char* kPlateCamera = "plate_camera";
inline constexpr const char* kTrayCamera = "tray_camera";
}  // namespace mjcf_names

// The turner held rigidly in the follower's hand: a handle along the hand's axis and a blade
// cranked by kCrank_rad so that it lies flat while the handle points down at the plate.
struct Turner {
  static constexpr double kHandleStart_m = 0.040;  // from the hand origin, along its axis
  // The handle is held at this angle to the hand's axis (about the hand's y), which keeps
  // the wrist pitch θ6 well clear of 0, the wrist singularity, over the whole task.
  static constexpr double kMount_rad = -1.3;
  static constexpr double kHandleLength_m = 0.140;
  static constexpr double kCrank_rad = -0.436;     // 25°, toward the hand's −x
  static constexpr double kBladeLength_m = 0.085;  // shorter than a pancake: it overhangs the tip
  static constexpr double kBladeHalfWidth_m = 0.045;
  static constexpr double kBladeThickness_m = 0.001;
  static constexpr double kMass_kg = 0.060;
  static constexpr double kFriction = 0.22;
};

std::string world_mjcf(const ObjectSpec& object);
std::string leader_mjcf();

// Compiles an MJCF text held in memory (through MuJoCo's virtual file system). The caller
// owns the model (mj_deleteModel). Throws std::runtime_error with MuJoCo's message.
mjModel_* load_mjcf(const std::string& xml);

}  // namespace turner::sil

#include "turner/sil/object_end.hpp"

#include <algorithm>

#include "turner/sil/demonstration.hpp"
#include "turner/sil/scene.hpp"

namespace turner::sil {

std::string object_end(const World& world) {
  if (world.unstable()) return "unstable";
  const ObjectPose end = world.object_pose();
  // On the tray even where it still lies partly on the blade (the arm is held where the run
  // ended): what the tray camera and a person judging the trial see.
  if (world.object_rests_on_tray() || (over_tray(end.x_m, end.y_m) && end.z_m < Tray::kSurfaceZ_m + kOnTrayHeight_m)) {
    return "tray";
  }
  if (over_plate(end.x_m, end.y_m) && end.z_m < HotPlate::kSurfaceZ_m + 0.03) return "plate";
  if (end.z_m > std::min(HotPlate::kSurfaceZ_m, Tray::kSurfaceZ_m) + 0.03) return "turner";
  return "dropped";
}

std::optional<std::string_view> describe_object_end(std::string_view end) {
  if (end == "tray") return "object on the tray";
  if (end == "plate") return "object left on the plate";
  if (end == "turner") return "object still on the turner";
  if (end == "dropped") return "object dropped beside plate and tray";
  if (end == "unstable") return "the simulation went unstable (MuJoCo restarted it)";
  return std::nullopt;
}

}  // namespace turner::sil

// Where the object ended a trial, from the simulation: for failure analysis in the reports,
// never for labels (those come from the cameras and θ2's torque, as in the paper).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "turner/sil/world.hpp"

namespace turner::sil {

// "tray" (lying on it, the blade possibly still touching it), "plate" (never carried off),
// "turner" (still on the blade), "dropped" (anywhere else), "unstable" (MuJoCo restarted the
// simulation: the trial counts as failed).
std::string object_end(const World& world);

// What one of those names means, for a report's list of failures; nothing for another name.
std::optional<std::string_view> describe_object_end(std::string_view end);

}  // namespace turner::sil

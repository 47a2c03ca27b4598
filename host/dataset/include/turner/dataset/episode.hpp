// One recorded trial, a demonstration or an autonomous run: what the paper's learning uses
// (Sec. IV-A, V-D). Both arms' θ, θ̇ and τ_res at the control rate, the commands (x, y, T),
// and the labels the self-supervised loop derives from sensor data (success, completion
// time). In a demonstration the leader is the operator's arm; in an autonomous run it is the
// model's prediction the follower was commanded with.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "turner/control/arm_response.hpp"
#include "turner/vision/image.hpp"

namespace turner::dataset {

enum class EpisodeSource : std::uint8_t { demonstration, autonomous };

struct EpisodeCommand {
  double x_m = 0.0;  // object position on the plate, from the start image
  double y_m = 0.0;
  double completion_time_s = 0.0;  // T: the commanded task completion time
};

struct Episode {
  std::string id;  // unique within a dataset, e.g. "demo-lower_left-T4-30g-1"
  EpisodeSource source = EpisodeSource::demonstration;
  std::string object;  // "pancake", "fried_egg", "hamburger_steak"
  double mass_kg = 0.0;
  std::uint64_t seed = 0;
  double rate_hz = 500.0;  // samples per second of the traces
  EpisodeCommand command;
  bool success = false;                        // judged from the end image (Sec. V-B)
  double measured_completion_time_s = -1;      // t_f from the θ2 reaction torque (Sec. V-A); < 0 if not found
  std::vector<control::ArmResponse> leader;    // one entry per sample
  std::vector<control::ArmResponse> follower;  // same length as leader
  vision::Image start_image;                   // the camera above the plate before the trial
  vision::Image end_image;                     // the camera above the tray after it

  // What only a simulation knows, kept to check the measurements against.
  struct Truth {
    double x_m = 0.0;  // where the object really started
    double y_m = 0.0;
    double object_tray_contact_s = -1.0;  // first contact of the object with the tray; < 0 if none
    bool object_on_tray = false;          // at rest on the tray at the end
    // First contact of the turner's blade with the tray; < 0 if none. θ2's reaction torque
    // feels the turner meeting the tray, not the object: where the object lands well before or
    // after the blade, t_f follows this moment rather than the object's.
    double turner_tray_contact_s = -1.0;
  };
  std::optional<Truth> truth;
};

}  // namespace turner::dataset

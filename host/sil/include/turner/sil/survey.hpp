// The operator's skill over the task's whole range, measured: the plan run at every position
// and commanded time, each trial labelled by the paper's measurements and checked against
// what the simulation knows. Also the time-compressed replay: a slow demonstration's leader
// path, driven faster without the operator's adaptations to speed.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "turner/sil/demonstration.hpp"

namespace turner::sil {

struct SurveyTrial {
  GridPosition position;
  double commanded_T_s;
  double mass_kg;
  int trial;
  bool success_vision;
  bool success_truth;
  double completion_time_s;  // measured t_f, < 0 if not found
  double tray_contact_s;     // ground truth, < 0 if none
  double position_error_m;   // start image vs true position
  std::optional<double> replayed_from_T_s;
  std::string object_end;  // where the object ended, from the simulation (object_end.hpp)
  // teleop, or safe when the device stopped the demonstration (then never a success).
  wire::Mode end_mode = wire::Mode::teleop;
  wire::SafeReason safe_reason = wire::SafeReason::none;
};

struct SurveyOptions {
  std::vector<GridPosition> positions;
  std::vector<double> times_s;
  std::vector<double> masses_kg;
  int trials = 1;
  std::uint64_t seed = 1;
  int threads = 2;
  // Replay mode: each trial drives the leader along a demonstration made at this T at the
  // same position, time-scaled to the trial's T.
  std::optional<double> replay_from_T_s;
};

std::vector<SurveyTrial> survey(const SurveyOptions& options,
                                const std::function<void(std::size_t, std::size_t)>& progress);

// The leader path of a recorded episode, time-scaled by T_new / T_recorded.
JointTrajectory leader_path(const dataset::Episode& episode, double time_scale);

}  // namespace turner::sil

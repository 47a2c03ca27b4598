// What the operator means to do with the turner, as a path of the blade's pose in time:
// reach behind the object, slide under it along the plate toward the far rim, lift it
// (tip up, so it rests against the heel), carry it to the tray, put it there (tip down so it
// slides off as the tip meets the tray, then press and pull the turner out), and retreat.
// Each segment moves with a minimum-jerk profile, as human reaching does.
#pragma once

#include <vector>

#include "turner/sil/scene.hpp"

namespace turner::sil {

struct BladeWaypoint {
  double x_m, y_m, z_m;
  double yaw_rad, pitch_rad, roll_rad;
};

// How the operator carries out the plan: the paper's humans vary in timing and placement.
struct OperatorStyle {
  double put_time_s;            // when the object is meant to touch the tray (T plus the human's error)
  double placement_dx_m = 0.0;  // where the blade meets the object, relative to the plan
  double placement_dy_m = 0.0;
  double lift_height_m = 0.08;
  double lift_pitch_rad = 0.25;
  double phase_jitter[5] = {0, 0, 0, 0, 0};  // relative changes of the phase durations
};

enum class TaskPhase : int { reach, slide, lift, transport, put, retreat, done };
const char* phase_name(TaskPhase p);

class TaskPlan {
 public:
  // Throws std::invalid_argument when the object position is off the plate or the put time
  // is outside what the plan supports (2.5 s to 16 s).
  TaskPlan(PlanarPosition object, const OperatorStyle& style);

  [[nodiscard]] BladeWaypoint at(double t_s) const;
  [[nodiscard]] TaskPhase phase(double t_s) const;
  [[nodiscard]] double duration_s() const { return segments_.back().end_s; }
  [[nodiscard]] double put_time_s() const { return put_time_s_; }

  static constexpr double kMinPutTime_s = 2.5;
  static constexpr double kMaxPutTime_s = 16.0;
  // The blade's resting pose above the plate, where every trial starts and ends.
  static BladeWaypoint home();

 private:
  // How a segment moves from its start to its end: minimum jerk from rest to rest, arriving
  // at a given speed (as a hand keeps moving into a contact), at constant speed, or leaving
  // at a given speed and coming to rest.
  enum class Profile : int { min_jerk, arrive_moving, steady, leave_moving };
  struct Segment {
    double start_s, end_s;
    BladeWaypoint from, to;
    bool around_base;  // interpolate in cylindrical coordinates about the robot's base
    TaskPhase phase;
    Profile profile;
    double end_rate;  // arrive_moving, leave_moving: progress per unit of normalised time at the moving end
  };
  void add(double duration_s, const BladeWaypoint& to, TaskPhase phase, bool around_base = false,
           Profile profile = Profile::min_jerk, double end_rate = 0.0);

  std::vector<Segment> segments_;
  double put_time_s_;
};

}  // namespace turner::sil

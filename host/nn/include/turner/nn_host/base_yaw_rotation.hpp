// A demonstration turned about the robot's base axis, as training augmentation. θ1 turns about
// the vertical, so the arm's inertia, gravity load and Coriolis terms do not depend on it:
// turning a recorded motion by δ about the base, object and all, is the same task for an
// object at the turned position, with the same torques. The demonstrations hold the object
// at two values of y only, and between them the model takes one side's path; turned copies
// fill the positions in between with paths whose reach varies with the command.
//
// Only the start (home) and the tray stay where they are: δ rises from 0 over the reach,
// holds through the slide and the lift (where the object is), and falls back to 0 in the
// carry, so the put lands where it did. The times are fractions of the episode's completion
// time label, as the operator's phase shares are (reach ~24 %, slide and lift to ~56 %, carry
// to ~88 %). τ is left as recorded: the rise and fall add only J·δ̈ (below 0.01 N·m).
#pragma once

#include "turner/nn_host/batch.hpp"
#include "turner/nn_host/min_max.hpp"

namespace turner::nn_host {

// Of the completion time: δ rises over [0, kYawRiseEnd), holds to kYawFallStart and falls to
// 0 by kYawFallEnd.
inline constexpr double kYawRiseEnd = 0.20;
inline constexpr double kYawFallStart = 0.60;
inline constexpr double kYawFallEnd = 0.85;

// δ(t) / δ and its time derivative [1/s] at t for completion time T.
struct YawProfile {
  double share;
  double rate_1_s;
};
YawProfile yaw_profile(double t_s, double completion_time_s);

// Turns the normalised sequence s (50 Hz, steps from the episode's start) by delta_rad about
// the base: θ1 and θ̇1 of the follower inputs, follower targets and leader targets, and the
// position command (x, y). m is the normalisation s was made with.
void rotate_about_base(SequenceData& s, const MinMax& m, double delta_rad);

}  // namespace turner::nn_host

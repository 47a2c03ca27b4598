#include "turner/nn_host/synthetic_demonstrations.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <numbers>

#include "turner/nn_host/random.hpp"

namespace turner::nn_host {
namespace {

using Pose = PerJoint<double>;

struct Position {
  const char* name;
  double x_m, y_m;
};
constexpr std::array<Position, 4> kPositions = {{{"lower_left", -0.05, -0.05},
                                                 {"upper_left", 0.05, -0.05},
                                                 {"lower_right", -0.05, 0.05},
                                                 {"upper_right", 0.05, 0.05}}};

// Phase ends as fractions of T: reach, slide, lift, transport, put.
constexpr std::array<double, 5> kPhaseEnd = {0.30, 0.45, 0.55, 0.85, 1.0};

Pose add(const Pose& a, const Pose& b) {
  Pose r;
  for (std::size_t i = 0; i < kJointCount; ++i) r[i] = a[i] + b[i];
  return r;
}

// Key poses: home, at the pancake (depends on x, y), pushed to the plate's edge, lifted with
// a wrist snap, over the tray, tilted to let the pancake slide off. θ3 stays 0.
std::array<Pose, 6> key_poses(double x, double y) {
  const Pose home = {0.0, 0.3, 0.0, -1.6, 0.0, 0.8, 0.0, 0.2};
  const Pose reach = add(home, {3.0 * y, 0.2 + 2.0 * x, 0.0, -0.3 + 1.5 * x, 0.5 * y, 0.2 - 1.0 * x, 2.0 * y, 0.0});
  const Pose slide = add(reach, {0.0, 0.08, 0.0, 0.10, 0.0, -0.10, 0.0, 0.0});
  const Pose lift = add(slide, {0.0, -0.10, 0.0, -0.20, 0.0, 0.50, 0.0, 0.0});
  const Pose carry = {0.9, 0.2, 0.0, -1.5, 0.1, 0.6, 0.3, 0.2};
  const Pose put = add(carry, {0.0, 0.10, 0.0, 0.0, 0.0, -0.60, 0.0, 0.0});
  return {home, reach, slide, lift, carry, put};
}

double minimum_jerk(double s) { return s <= 0 ? 0 : s >= 1 ? 1 : s * s * s * (10 - 15 * s + 6 * s * s); }

// sin² bump over [a, b].
double bump(double t, double a, double b) {
  if (t <= a || t >= b) return 0.0;
  const double s = std::sin(std::numbers::pi * (t - a) / (b - a));
  return s * s;
}

struct Trial {
  double duration_s;  // the operator's actual completion time
  std::array<Pose, 6> poses;
  Pose tremor_phase;
};

Pose leader_path(const Trial& trial, double t) {
  const double u = t / trial.duration_s;
  std::size_t k = 0;
  while (k + 1 < kPhaseEnd.size() && u > kPhaseEnd[k]) ++k;
  const double start = k == 0 ? 0.0 : kPhaseEnd[k - 1];
  const double s = minimum_jerk((u - start) / (kPhaseEnd[k] - start));
  Pose q;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    q[i] = trial.poses[k][i] + s * (trial.poses[k + 1][i] - trial.poses[k][i]);
    if (i != joint(3) && i != joint(8))
      q[i] += 0.004 * std::sin(2 * std::numbers::pi * 0.7 * t + trial.tremor_phase[i]);
  }
  return q;
}

dataset::Episode record(const Trial& trial, const std::string& id, const Position& at, double completion_time_s,
                        double mass_kg, const SyntheticOptions& o, SplitMix64& rng) {
  dataset::Episode e;
  e.id = id;
  e.object = "pancake";
  e.mass_kg = mass_kg;
  e.seed = rng.state();
  e.rate_hz = o.rate_hz;
  e.command = {at.x_m, at.y_m, completion_time_s};
  e.success = true;
  e.measured_completion_time_s = trial.duration_s;

  const double dt = 1.0 / o.rate_hz;
  const auto samples = static_cast<std::size_t>((trial.duration_s + o.hold_s) * o.rate_hz);
  const double lag = std::exp(-dt / 0.015);  // the follower's 15 ms tracking lag
  // θ̇ as the controller measures it: pseudo-differentiation of the encoder angle (Sec. III-C).
  const double cutoff_rad_s = 20.0;
  const double derivative_pole = std::exp(-cutoff_rad_s * dt);
  const double encoder = 2 * std::numbers::pi / 4096;
  const double T = trial.duration_s;
  const Pose contact = {0.0, 1.0, 0.0, 0.5, 0.0, 0.3, 0.0, 0.0};   // N·m per unit of contact
  const Pose lever = {0.0, 0.30, 0.0, 0.20, 0.0, 0.08, 0.0, 0.0};  // [m]
  const double drag_Nm_s = 0.08;  // the turner's and the pancake's resistance to motion
  Pose follower = leader_path(trial, 0.0);
  Pose measured_leader{}, measured_follower{}, omega_leader{}, omega_follower{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    measured_leader[i] = std::round(follower[i] / encoder) * encoder;
    measured_follower[i] = measured_leader[i];
  }
  for (std::size_t n = 0; n < samples; ++n) {
    const double t = static_cast<double>(n) * dt;
    const Pose leader = leader_path(trial, t);
    const double pressing = bump(t, kPhaseEnd[0] * T, kPhaseEnd[2] * T) * (0.6 + 4.0 * mass_kg);
    const double carried = minimum_jerk((t - kPhaseEnd[1] * T) / (0.1 * T)) * (1 - minimum_jerk((t - T) / (0.05 * T)));
    control::ArmResponse l{}, f{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const bool moving = i != joint(3) && i != joint(8);
      const double tau_f = moving
                               ? -pressing * contact[i] - mass_kg * 9.81 * lever[i] * carried * std::cos(follower[i]) -
                                     drag_Nm_s * omega_follower[i]
                               : 0.0;
      follower[i] = lag * follower[i] + (1 - lag) * leader[i] + tau_f / 2000.0;
      const double leader_now = std::round(leader[i] / encoder) * encoder;
      const double follower_now = std::round(follower[i] / encoder) * encoder;
      omega_leader[i] =
          derivative_pole * omega_leader[i] + (1 - derivative_pole) * (leader_now - measured_leader[i]) / dt;
      omega_follower[i] =
          derivative_pole * omega_follower[i] + (1 - derivative_pole) * (follower_now - measured_follower[i]) / dt;
      measured_leader[i] = leader_now;
      measured_follower[i] = follower_now;
      const double noise = moving ? 0.003 : 0.0;
      l.theta[i] = static_cast<float>(leader_now);
      f.theta[i] = static_cast<float>(follower_now);
      l.omega[i] = static_cast<float>(omega_leader[i]);
      f.omega[i] = static_cast<float>(omega_follower[i]);
      f.tau[i] = static_cast<float>(tau_f + rng.uniform(-noise, noise));
      l.tau[i] = static_cast<float>(-tau_f + rng.uniform(-noise, noise));
    }
    e.leader.push_back(l);
    e.follower.push_back(f);
  }
  return e;
}

}  // namespace

DemonstrationSplit synthetic_demonstrations(const SyntheticOptions& o) {
  DemonstrationSplit split;
  split.source = fmt::format("synthetic seed {}", o.seed);
  SplitMix64 rng(o.seed);
  for (const Position& at : kPositions) {
    for (const double T : o.completion_times_s) {
      for (const double mass : o.masses_kg) {
        for (int trial_number = 1; trial_number <= 2; ++trial_number) {
          Trial trial;
          trial.duration_s = T * rng.uniform(0.95, 1.05);
          trial.poses = key_poses(at.x_m, at.y_m);
          for (std::size_t k = 1; k < trial.poses.size(); ++k) {
            for (std::size_t i = 0; i < kJointCount; ++i) {
              if (i != joint(3) && i != joint(8)) trial.poses[k][i] += rng.uniform(-0.02, 0.02);
            }
          }
          for (double& phase : trial.tremor_phase) phase = rng.uniform(0, 2 * std::numbers::pi);
          const std::string id = fmt::format("synthetic-{}-T{:g}-{:g}g-{}", at.name, T, mass * 1000, trial_number);
          auto& set = trial_number == 1 ? split.training : split.validation;
          set.push_back(record(trial, id, at, T, mass, o, rng));
        }
      }
    }
  }
  return split;
}

}  // namespace turner::nn_host

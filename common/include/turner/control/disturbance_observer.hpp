// Disturbance observer, eq. (17): τ̂_dis = g/(s + g)·(τ_ref − J·θ̈).
//
// Here τ_ref is the torque the motor applied, as in the plant model of eqs. (9)–(16); so the
// estimate is everything that is not nominal inertia (reaction force, friction, gravity),
// which is what makes eqs. (18)–(25) recover τ_res by subtracting the friction and gravity
// models. Eq. (17) as printed also subtracts τ_res; that would make (18)–(25) circular, so
// the form above, the one consistent with (9)–(16), is implemented.
//
// Discretisation: the motor torque is held over each period, so the period from k−1 to k
// obeys J·(θ̇[k] − θ̇[k−1])/Δt = τ_ref[k−1] − τ_dis[k−1]. That raw disturbance of the last
// period is passed through the matched-pole lag: a disturbance step is followed with time
// constant exactly 1/g (one period late, which is causal and unavoidable).
#pragma once

#include "turner/control/first_order_lag.hpp"

namespace turner::control {

class DisturbanceObserver {
 public:
  DisturbanceObserver() = default;
  DisturbanceObserver(float inertia, float cutoff_rad_s, float period_s)
      : lag_(cutoff_rad_s, period_s), inertia_over_period_(inertia / period_s) {}

  // Starts from a known velocity and a prior estimate (the gravity load at rest, say).
  void reset(float velocity, float estimate) {
    previous_velocity_ = velocity;
    lag_.reset(estimate);
  }

  // velocity: θ̇[k]; applied_torque: the motor torque held since k−1.
  float update(float velocity, float applied_torque) {
    const float raw = applied_torque - inertia_over_period_ * (velocity - previous_velocity_);
    previous_velocity_ = velocity;
    return lag_.update(raw);
  }

  [[nodiscard]] float estimate() const { return lag_.value(); }

 private:
  FirstOrderLag lag_;
  float inertia_over_period_ = 0.0f;
  float previous_velocity_ = 0.0f;
};

}  // namespace turner::control

// One joint's reaction torque with the observer's two lags matched, for telling when a
// contact began.
//
// The RFOB (eqs. 17–25) subtracts J·θ̈ with θ̈ the difference of the pseudo-differentiated
// velocity, which has already passed the lag G = g/(s + g) once; the observer's own lag then
// filters it a second time, while the motor torque passes it only once:
//   τ_res = G·τ_applied − J·G²·θ̈ − m = G·(τ_applied − J·θ̈) − m + J·G·(1 − G)·θ̈.
// The last term is the arm's own motion left in τ_res: about J·θ⃛/g, the jerk over the
// cut-off, so at θ2 (J ≈ 0.1 kg·m², 15 rad/s) a change of deceleration of 40 rad/s³ as the
// turner comes down over the tray reads as 0.3 N·m, as steep as a gentle press. Passing
// τ_res + J·G²·θ̈ (what the observer took off) through the lag once more and taking J·G²·θ̈
// off again gives the torque side the same two lags as the acceleration side,
//   G·(τ_res + J·G²·θ̈) − J·G²·θ̈ = G²·(τ_applied − J·θ̈) − G·m,
// which leaves the reaction (and the model's errors) behind two lags and no motion at all.
// The control loop keeps the paper's τ_res: this is only for reading it.
//
// The observer's acceleration is the velocity's difference through the same lag, which is
// what the pseudo-differentiator computes from its input; with the same matched-pole lag the
// cancellation is exact in discrete time. Allocation-free, for the device as well.
#pragma once

#include "turner/control/first_order_lag.hpp"
#include "turner/control/pseudo_differentiator.hpp"

namespace turner::control {

class LagMatchedReaction {
 public:
  LagMatchedReaction() = default;
  // inertia, cutoff and period: those of the observer that produced τ_res.
  LagMatchedReaction(float inertia, float cutoff_rad_s, float period_s)
      : acceleration_(cutoff_rad_s, period_s), torque_lag_(cutoff_rad_s, period_s), inertia_(inertia) {}

  // omega: the pseudo-differentiated θ̇ at this tick; tau_res: the RFOB's output at this tick.
  // The first sample after construction or reset() starts the lags at rest there.
  float update(float omega, float tau_res) {
    if (!primed_) {
      acceleration_.reset(omega);
      torque_lag_.reset(tau_res);
      primed_ = true;
    }
    // J·G²·θ̈ as the observer took it off: the velocity's difference through its lag.
    const float inertial = inertia_ * acceleration_.update(omega);
    return torque_lag_.update(tau_res + inertial) - inertial;
  }

  void reset() { primed_ = false; }

 private:
  PseudoDifferentiator acceleration_;  // of θ̇: θ̈ as the observer has it
  FirstOrderLag torque_lag_;
  float inertia_ = 0.0f;
  bool primed_ = false;
};

}  // namespace turner::control

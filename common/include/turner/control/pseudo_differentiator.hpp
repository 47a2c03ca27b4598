// Angular velocity from encoder angle: θ̇ = g·s/(s + g)·θ (Sec. III-B, "pseudo-differential").
//
// Discretised as the backward difference (θ[k] − θ[k−1])/Δt through the matched-pole lag of
// first_order_lag.hpp. For a ramp θ = ω·t the output is exactly ω·(1 − e^(−g·t)) at the
// samples, so the velocity step response has time constant 1/g.
#pragma once

#include "turner/control/first_order_lag.hpp"

namespace turner::control {

class PseudoDifferentiator {
 public:
  PseudoDifferentiator() = default;
  PseudoDifferentiator(float cutoff_rad_s, float period_s)
      : lag_(cutoff_rad_s, period_s), inv_period_(1.0f / period_s) {}

  // Starts at rest at angle theta: the first update after this sees no jump.
  void reset(float theta) {
    previous_ = theta;
    lag_.reset(0.0f);
  }

  float update(float theta) {
    const float difference = (theta - previous_) * inv_period_;
    previous_ = theta;
    return lag_.update(difference);
  }

  [[nodiscard]] float velocity() const { return lag_.value(); }

 private:
  FirstOrderLag lag_;
  float inv_period_ = 0.0f;
  float previous_ = 0.0f;
};

}  // namespace turner::control

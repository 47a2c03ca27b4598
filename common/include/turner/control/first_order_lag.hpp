// The discrete first-order lag g/(s + g) shared by the pseudo-differentiator and the
// disturbance observer.
//
// Discretisation: the pole is matched, a = e^(−g·Δt), and the input is held over the
// period, y[k] = a·y[k−1] + (1 − a)·u[k]. Unlike backward Euler (which stretches the time
// constant by g·Δt/2, 2 % at g = 20 rad/s and Δt = 2 ms) the sampled step response is exactly
// 1 − e^(−g·t), and the DC gain is exactly 1.
#pragma once

#include "turner/math/scalar.hpp"

namespace turner::control {

class FirstOrderLag {
 public:
  FirstOrderLag() = default;
  FirstOrderLag(float cutoff_rad_s, float period_s) : a_(math::exp(-cutoff_rad_s * period_s)), b_(1.0f - a_) {}

  float update(float u) {
    y_ = a_ * y_ + b_ * u;
    return y_;
  }
  void reset(float y) { y_ = y; }
  [[nodiscard]] float value() const { return y_; }

 private:
  float a_ = 0.0f;
  float b_ = 1.0f;
  float y_ = 0.0f;
};

}  // namespace turner::control

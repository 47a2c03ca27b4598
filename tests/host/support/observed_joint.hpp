// One joint through the RFOB, for tests that need its τ_res from a known motion and reaction:
// an inertia J (the observer's nominal J exactly) driven along an acceleration profile with a
// reaction torque against it, its encoder angle through the pseudo-differentiator and the
// disturbance observer as in reaction_force_observer.cpp (no gravity or friction model).
#pragma once

#include <vector>

#include "turner/control/disturbance_observer.hpp"
#include "turner/control/pseudo_differentiator.hpp"

namespace turner::testing {

struct ObservedSample {
  float time_s;
  float omega;    // the pseudo-differentiated velocity
  float tau_res;  // the observer's output
};

// Moving at omega0 and settled for a second before t = 0; samples from t = 0 on.
template <typename Acceleration, typename Reaction>
std::vector<ObservedSample> observe_joint(float inertia, float cutoff_rad_s, float period_s, double omega0,
                                          Acceleration acceleration, Reaction reaction, int samples) {
  control::PseudoDifferentiator differentiator(cutoff_rad_s, period_s);
  control::DisturbanceObserver observer(inertia, cutoff_rad_s, period_s);
  differentiator.reset(0.0f);
  observer.reset(static_cast<float>(omega0), 0.0f);
  const double dt = static_cast<double>(period_s);
  const int settle = static_cast<int>(1.0 / dt);
  double theta = 0.0, omega = omega0;
  std::vector<ObservedSample> out;
  for (int k = -settle; k < samples; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double a = k < 0 ? 0.0 : acceleration(t);
    const double d = k < 0 ? 0.0 : reaction(t);
    // The torque held over this period gives the acceleration with the reaction against it.
    const auto held = static_cast<float>(static_cast<double>(inertia) * a + d);
    theta += dt * (omega + 0.5 * a * dt);
    omega += a * dt;
    const float w = differentiator.update(static_cast<float>(theta));
    const float tau_res = observer.update(w, held);
    if (k >= 0) out.push_back({static_cast<float>(t), w, tau_res});
  }
  return out;
}

}  // namespace turner::testing

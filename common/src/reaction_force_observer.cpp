#include "turner/control/reaction_force_observer.hpp"

namespace turner::control {

ReactionForceObserver::ReactionForceObserver(const ArmModel& model, const PerJoint<float>& cutoff_rad_s, float period_s)
    : model_(model) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    differentiators_[i] = PseudoDifferentiator(cutoff_rad_s[i], period_s);
    observers_[i] = DisturbanceObserver(model.inertia[i], cutoff_rad_s[i], period_s);
  }
}

// The arm is assumed at rest with no external load: the disturbance estimate starts at the
// modelled gravity torque, so a DOB-compensated arm does not sag while the estimate settles.
void ReactionForceObserver::reset(const PerJoint<float>& theta) {
  disturbance_ = model_torque(model_, theta, PerJoint<float>{});
  for (std::size_t i = 0; i < kJointCount; ++i) {
    differentiators_[i].reset(theta[i]);
    observers_[i].reset(0.0f, disturbance_[i]);
  }
  response_ = ArmResponse{theta, {}, {}};
}

const ArmResponse& ReactionForceObserver::update(const PerJoint<float>& theta, const PerJoint<float>& applied_torque) {
  response_.theta = theta;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    response_.omega[i] = differentiators_[i].update(theta[i]);
    disturbance_[i] = observers_[i].update(response_.omega[i], applied_torque[i]);
  }
  const PerJoint<float> m = model_torque(model_, response_.theta, response_.omega);
  for (std::size_t i = 0; i < kJointCount; ++i) response_.tau[i] = disturbance_[i] - m[i];  // eqs. (18)–(25)
  return response_;
}

}  // namespace turner::control

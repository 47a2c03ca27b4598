#include "turner/control/arm_model.hpp"

#include "turner/math/scalar.hpp"

namespace turner::control {

PerJoint<float> model_torque(const ArmModel& model, const PerJoint<float>& theta, const PerJoint<float>& omega) {
  PerJoint<float> m{};
  for (std::size_t i = 0; i < kJointCount; ++i) m[i] = model.friction[i] * omega[i];
  const float sin_shoulder = math::sin(theta[joint(2)]);
  const float sin_elbow = math::sin(theta[joint(2)] + theta[joint(4)]);
  m[joint(2)] += model.gravity.m1 * sin_shoulder - model.gravity.m2 * sin_elbow;
  m[joint(4)] += -model.gravity.m3 * sin_elbow;
  return m;
}

}  // namespace turner::control

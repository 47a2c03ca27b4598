// Steps a SIL world with both arms held at a pose by stiff joint PD loops (and no hand on
// the leader), for tests of what the scene does on its own: the object sliding, settling.
#pragma once

#include "turner/sil/world.hpp"

namespace turner::testing {

inline void step_with_arms_held(turner::sil::World& world, const turner::PerJoint<double>& pose, double seconds) {
  using turner::sil::ArmSide;
  auto hold = [&](ArmSide side) {
    const turner::PerJoint<double> q = world.angles(side);
    const turner::PerJoint<double> v = world.velocities(side);
    turner::PerJoint<double> tau{};
    for (std::size_t i = 0; i < tau.size(); ++i) tau[i] = 30.0 * (pose[i] - q[i]) - 1.0 * v[i];
    return tau;
  };
  for (int k = 0; k < static_cast<int>(seconds / turner::sil::World::kTimestep_s); ++k) {
    world.step(hold(ArmSide::leader), hold(ArmSide::follower), turner::PerJoint<double>{});
  }
}

}  // namespace turner::testing

// The controller configuration for the SIL arms. Gains, inertias, friction and cut-offs are
// the paper's (Tables I and II; the model's joint damping is Table II's D). The gravity
// coefficients M1–M3 of eqs. (10) and (12) are identified on the simulated arms by least
// squares, as the paper identified its own, since the simulated links, turner included,
// are not the paper's.
#pragma once

#include "turner/control/controller_config.hpp"
#include "turner/sil/world.hpp"

namespace turner::sil {

struct GravityFit {
  crane_x7::GravityCoefficients coefficients;
  double rms_residual_Nm;  // of θ2's and θ4's gravity torque over the identification poses
};

GravityFit identify_gravity(const World& world, ArmSide arm);

control::ControllerConfig sil_controller_config(const World& world);

}  // namespace turner::sil

// The controller configuration for the SIL arms. Gains and cut-offs are the paper's (Table I,
// Sec. III-C) and so is the friction (the model's joint damping is Table II's D). The inertias
// J and the gravity coefficients M1–M3 of eqs. (9)–(16) are identified on the simulated arms,
// as the paper identified its own, since the simulated links, turner included, are not the
// paper's: the gains of Table I act through J (eqs. 3–4), so they only behave as designed
// with the arm's own J.
#pragma once

#include "turner/control/controller_config.hpp"
#include "turner/sil/world.hpp"

namespace turner::sil {

struct GravityFit {
  crane_x7::GravityCoefficients coefficients;
  double rms_residual_Nm;  // of θ2's and θ4's gravity torque over the identification poses
};

GravityFit identify_gravity(const World& world, ArmSide arm);

// The diagonal of the joint-space inertia averaged over the working postures: the J of the
// decoupled model of eqs. (9)–(16) that fits the arm best.
PerJoint<float> identify_inertia(const World& world, ArmSide arm);

control::ControllerConfig sil_controller_config(const World& world);

}  // namespace turner::sil

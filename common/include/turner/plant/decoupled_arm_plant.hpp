// A simulated arm that obeys the identified model of eqs. (9)–(16) exactly:
//   J_i·θ̈_i = τ_motor,i − τ_ext,i − m_i(θ, θ̇)
// with τ_ext the reaction torque of whatever the arm touches (an operator's hand, a wall).
// It is the plant of the controller's own tests and of the on-target cross-checks; the
// MuJoCo world is the faithful one. Freestanding, so the Cortex-M builds run it too.
//
// Integration: semi-implicit Euler over sub-steps of one control period, the motor torque
// held (zero-order hold, as a servo's current loop does between commands).
#pragma once

#include "turner/control/arm_model.hpp"
#include "turner/robot/joints.hpp"

namespace turner::plant {

class DecoupledArmPlant {
 public:
  DecoupledArmPlant(const control::ArmModel& model, const PerJoint<float>& theta) : model_(model), theta_(theta) {}

  // external(θ, θ̇) → τ_ext is evaluated at every sub-step.
  template <typename External>
  void advance(const PerJoint<float>& tau_motor, float period_s, int substeps, External&& external) {
    const float h = period_s / static_cast<float>(substeps);
    for (int s = 0; s < substeps; ++s) {
      const PerJoint<float> load = external(theta_, omega_);
      const PerJoint<float> m = control::model_torque(model_, theta_, omega_);
      for (std::size_t i = 0; i < kJointCount; ++i) {
        omega_[i] += h * (tau_motor[i] - load[i] - m[i]) / model_.inertia[i];
        theta_[i] += h * omega_[i];
      }
    }
  }

  // What a 4096-count encoder reports: θ rounded to the nearest count.
  [[nodiscard]] PerJoint<float> encoder(float counts_per_rev) const {
    const float count_rad = 6.28318531f / counts_per_rev;
    PerJoint<float> out{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const float counts = theta_[i] / count_rad;
      const float rounded = static_cast<float>(static_cast<int>(counts >= 0.0f ? counts + 0.5f : counts - 0.5f));
      out[i] = rounded * count_rad;
    }
    return out;
  }

  [[nodiscard]] const PerJoint<float>& theta() const { return theta_; }
  [[nodiscard]] const PerJoint<float>& omega() const { return omega_; }

 private:
  control::ArmModel model_;
  PerJoint<float> theta_;
  PerJoint<float> omega_{};
};

}  // namespace turner::plant

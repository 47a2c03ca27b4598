// The teleoperation set-up of Fig. 6 reduced to the identified joint model: a leader arm
// moved by an operator's hand, a follower arm that meets a stiff wall, both driven by the
// bilateral controller through 4096-count encoders. It exercises eqs. (1)–(4) and (17)–(25)
// end to end without the MuJoCo world, on the host and on the Cortex-M targets alike.
#pragma once

#include <cstddef>

#include "turner/control/bilateral_controller.hpp"
#include "turner/plant/decoupled_arm_plant.hpp"

namespace turner::plant {

// The operator's arm as an impedance pulling the leader toward a target posture.
struct Hand {
  PerJoint<float> stiffness;  // [N·m/rad]
  PerJoint<float> damping;    // [N·m·s/rad]
};

// A spring–damper wall met by one follower joint when it passes position_rad going up. It
// only pushes: a wall does not pull the joint back when it leaves.
struct Wall {
  std::size_t joint;
  float position_rad;
  float stiffness;  // [N·m/rad]
  float damping;    // [N·m·s/rad]

  [[nodiscard]] float reaction(float theta, float omega) const {
    const float depth = theta - position_rad;
    if (depth <= 0.0f) return 0.0f;
    const float push = stiffness * depth + damping * omega;
    return push > 0.0f ? push : 0.0f;
  }
};

class BilateralRig {
 public:
  static constexpr int kSubsteps = 20;              // 100 µs integration steps
  static constexpr float kEncoderCounts = 4096.0f;  // per revolution, as the servos

  BilateralRig(control::BilateralController& controller, const PerJoint<float>& theta, const Hand& hand,
               const Wall& wall)
      : controller_(controller),
        leader_(controller.config().leader, theta),
        follower_(controller.config().follower, theta),
        hand_(hand),
        wall_(wall) {
    controller_.reset(leader_.encoder(kEncoderCounts), follower_.encoder(kEncoderCounts));
  }

  // One control period with the hand pulling toward target: sense, control, then the plants
  // advance under the held motor torques.
  const control::BilateralStep& step(const PerJoint<float>& target) {
    const control::BilateralStep& s =
        controller_.tick(leader_.encoder(kEncoderCounts), follower_.encoder(kEncoderCounts));
    const float period = controller_.config().period_s;
    leader_.advance(s.leader.tau_motor, period, kSubsteps, [&](const PerJoint<float>& th, const PerJoint<float>& om) {
      PerJoint<float> load{};
      for (std::size_t i = 0; i < kJointCount; ++i) {
        hand_torque_[i] = hand_.stiffness[i] * (target[i] - th[i]) - hand_.damping[i] * om[i];
        load[i] = -hand_torque_[i];  // the hand drives the leader: a negative load
      }
      return load;
    });
    follower_.advance(s.follower.tau_motor, period, kSubsteps,
                      [&](const PerJoint<float>& th, const PerJoint<float>& om) {
                        PerJoint<float> load{};
                        wall_torque_ = wall_.reaction(th[wall_.joint], om[wall_.joint]);
                        load[wall_.joint] = wall_torque_;
                        return load;
                      });
    return s;
  }

  [[nodiscard]] const DecoupledArmPlant& leader() const { return leader_; }
  [[nodiscard]] const DecoupledArmPlant& follower() const { return follower_; }
  [[nodiscard]] const PerJoint<float>& hand_torque() const { return hand_torque_; }  // at the last sub-step
  [[nodiscard]] float wall_torque() const { return wall_torque_; }                   // at the last sub-step

 private:
  control::BilateralController& controller_;
  DecoupledArmPlant leader_;
  DecoupledArmPlant follower_;
  Hand hand_;
  Wall wall_;
  PerJoint<float> hand_torque_{};
  float wall_torque_ = 0.0f;
};

}  // namespace turner::plant

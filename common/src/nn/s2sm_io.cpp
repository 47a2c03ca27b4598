#include "turner/nn/s2sm_io.hpp"

namespace turner::nn {

void pack_response(const control::ArmResponse& arm, std::span<float, kResponseValues> out) {
  for (std::size_t k = 0; k < kLearnedJointCount; ++k) {
    const std::size_t i = joint(kLearnedJoints[k]);
    out[k] = arm.theta[i];
    out[kLearnedJointCount + k] = arm.omega[i];
    out[2 * kLearnedJointCount + k] = arm.tau[i];
  }
}

control::ArmResponse unpack_response(std::span<const float, kResponseValues> values, float theta3_hold_rad) {
  control::ArmResponse arm{};
  arm.theta[joint(3)] = theta3_hold_rad;
  for (std::size_t k = 0; k < kLearnedJointCount; ++k) {
    const std::size_t i = joint(kLearnedJoints[k]);
    arm.theta[i] = values[k];
    arm.omega[i] = values[kLearnedJointCount + k];
    arm.tau[i] = values[2 * kLearnedJointCount + k];
  }
  return arm;
}

void pack_input(const control::ArmResponse& follower, const TaskCommand& command, std::span<float, kInputs> out) {
  pack_response(follower, out.first<kResponseValues>());
  out[kResponseValues] = command.x_m;
  out[kResponseValues + 1] = command.y_m;
  out[kResponseValues + 2] = command.completion_time_s;
}

}  // namespace turner::nn

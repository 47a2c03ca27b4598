// How an arm's response and the task commands become the model's 24 inputs, and how its 42
// outputs become the next follower and leader responses (Sec. IV-B, V-A). θ3 is held by
// position control and not learned, so 7 of the 8 joints are: θ1, θ2, θ4…θ8.
// Value order inside a response: θ of the 7 joints, then θ̇, then τ_res.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "turner/control/arm_response.hpp"
#include "turner/nn/model_dims.hpp"

namespace turner::nn {

inline constexpr std::size_t kLearnedJointCount = 7;
inline constexpr std::array<std::size_t, kLearnedJointCount> kLearnedJoints = {1, 2, 4, 5, 6, 7, 8};  // paper numbers
static_assert(3 * kLearnedJointCount == kResponseValues);

struct TaskCommand {
  float x_m = 0.0f;  // object position on the plate
  float y_m = 0.0f;
  float completion_time_s = 0.0f;  // T
};

void pack_response(const control::ArmResponse& arm, std::span<float, kResponseValues> out);

// θ3 is set to its hold angle with zero velocity and torque.
control::ArmResponse unpack_response(std::span<const float, kResponseValues> values, float theta3_hold_rad);

// [follower response (21), x, y, T].
void pack_input(const control::ArmResponse& follower, const TaskCommand& command, std::span<float, kInputs> out);

inline std::span<const float, kResponseValues> predicted_follower(std::span<const float, kOutputs> output) {
  return output.first<kResponseValues>();
}
inline std::span<const float, kResponseValues> predicted_leader(std::span<const float, kOutputs> output) {
  return output.last<kResponseValues>();
}

}  // namespace turner::nn

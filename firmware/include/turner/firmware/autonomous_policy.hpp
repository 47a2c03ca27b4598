// Autonomous operation (Sec. IV-C): every 20 ms the S2SM model takes the follower's response
// and the commands (x, y, T) and predicts the next leader response, which eq. (4) then
// tracks as the follower's command. The step is sliced over the first nine 2 ms ticks of
// each period (sliced_step.hpp), so the prediction is ready one tick before the next input.
// An output that is not finite, lies far outside the training range, or commands a joint
// beyond its limits stops the run: the caller goes to SAFE.
#pragma once

#include <array>

#include "turner/control/controller_config.hpp"
#include "turner/math/scalar.hpp"
#include "turner/nn/s2sm_io.hpp"
#include "turner/nn/sliced_step.hpp"
#include "turner/robot/crane_x7.hpp"

namespace turner::firmware {

inline constexpr std::uint32_t kTicksPerInference =
    static_cast<std::uint32_t>(crane_x7::kInferencePeriod_s / crane_x7::kControlPeriod_s + 0.5f);
inline constexpr std::uint32_t kSlicedTicks = kTicksPerInference - 1;
// Normalised outputs lie in [−1, 1] over the training data; beyond twice that the model is
// extrapolating and its command is not trusted.
inline constexpr float kOutputBound = 2.0f;

enum class PolicyStatus : std::uint8_t { running, bad_output };

template <nn::LstmEngine Engine>
class AutonomousPolicy {
 public:
  explicit AutonomousPolicy(Engine& engine) : engine_(engine), step_(engine) {}

  // The follower holds where it is until the first prediction.
  void start(const control::ArmResponse& follower, const nn::TaskCommand& task) {
    engine_.reset();
    task_ = task;
    command_ = control::ArmResponse{follower.theta, {}, {}};
    phase_ = 0;
    budget_ = nn::budget_for_ticks(engine_.dims(), kSlicedTicks);
    predictions_ = 0;
  }

  PolicyStatus tick(const control::ArmResponse& follower, const control::ControllerConfig& config) {
    if (phase_ == 0) {
      nn::pack_input(follower, task_, input_);
      step_.start(input_);
    }
    phase_ = (phase_ + 1) % kTicksPerInference;
    if (step_.done()) return PolicyStatus::running;
    step_.run(budget_);
    if (!step_.done()) return PolicyStatus::running;
    for (const float y : engine_.output_normalised()) {
      if (!math::is_finite(y) || math::abs(y) > kOutputBound) return PolicyStatus::bad_output;
    }
    const control::ArmResponse next =
        nn::unpack_response(nn::predicted_leader(engine_.output()), config.theta3_hold_rad);
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (config.limits.out_of_range(i, next.theta[i])) return PolicyStatus::bad_output;
    }
    command_ = next;
    ++predictions_;
    return PolicyStatus::running;
  }

  // The leader response eq. (4) tracks now.
  [[nodiscard]] const control::ArmResponse& command() const { return command_; }
  [[nodiscard]] std::uint32_t predictions() const { return predictions_; }

 private:
  Engine& engine_;
  nn::SlicedStep<Engine> step_;
  nn::TaskCommand task_{};
  std::array<float, nn::kInputs> input_{};
  control::ArmResponse command_{};
  std::uint32_t phase_ = 0;
  std::uint32_t budget_ = 0;
  std::uint32_t predictions_ = 0;
};

}  // namespace turner::firmware

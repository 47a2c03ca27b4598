// The task completion time t_f of Sec. V-A, from the follower's sensors alone: the moment
// the turner is pressed onto the tray to put the object down, seen as θ2's reaction torque
// rising past a threshold (1.2 N·m in the paper) while θ1 says the arm is over the tray
// (the putting phase, told apart from the sliding phase by an angle threshold on θ1).
//
// The reaction torque comes through the disturbance observer, a first-order lag of 1/g
// (67 ms for θ2's 15 rad/s): the threshold crossing itself trails the contact by tens of
// milliseconds depending on how hard the operator presses. The detector therefore reports
// the onset of the rise that crossed the threshold: walking back from the crossing, the
// lowest point of the torque before it rises again by more than a noise margin, where the
// turner's impact on the tray turned it around. The crossing only identifies which rise is
// the put.
//
// Streaming and allocation-free, so that the firmware can run it on the device as well.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

namespace turner::task {

struct CompletionTimeParameters {
  float threshold_Nm = 1.2f;
  // +1 when pressing down on the tray makes θ2's reaction torque positive, −1 when it makes
  // it negative (it depends on the joint's angle convention).
  float press_sign = 1.0f;
  // The arm is over the tray when θ1 is beyond this angle, on the side given by its sign.
  float put_theta1_rad = -0.45f;
  // Larger than the observer's noise from the encoders' quantisation, smaller than the dip
  // the impact makes [N·m].
  float basin_margin_Nm = 0.15f;
};

class CompletionTimeDetector {
 public:
  explicit CompletionTimeDetector(const CompletionTimeParameters& parameters = {}) : parameters_(parameters) {}

  // One control period's sample. Returns t_f once, at the sample that crosses the threshold.
  std::optional<float> update(float time_s, float theta1_rad, float tau2_Nm);

  [[nodiscard]] std::optional<float> completion_time() const { return completion_time_; }
  [[nodiscard]] std::optional<float> crossing_time() const { return crossing_time_; }
  void reset();

 private:
  static constexpr std::size_t kHistory = 200;  // 0.4 s at 500 Hz: longer than the put's rise

  [[nodiscard]] bool over_tray(float theta1_rad) const;

  CompletionTimeParameters parameters_;
  std::array<float, kHistory> times_{};
  std::array<float, kHistory> pressing_{};
  std::size_t count_ = 0;  // samples in the history, up to kHistory
  std::size_t next_ = 0;
  std::optional<float> completion_time_;
  std::optional<float> crossing_time_;
};

}  // namespace turner::task

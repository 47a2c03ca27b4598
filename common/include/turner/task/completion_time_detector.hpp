// The task completion time t_f of Sec. V-A, from the follower's sensors alone: the moment
// the turner is pressed onto the tray to put the object down, seen as θ2's reaction torque
// rising past a threshold (1.2 N·m in the paper) while θ1 says the arm is over the tray
// (the putting phase, told apart from the sliding phase by an angle threshold on θ1).
//
// The reaction torque comes through the disturbance observer, a first-order lag of 1/g
// (67 ms for θ2's 15 rad/s), and the operator's press builds up over a few tenths of a
// second: the threshold crossing itself trails the contact by 0.3–0.4 s. The crossing only
// identifies which rise is the put; the detector reports where that rise began. It reads
// τ_res with the observer's lags matched (lag_matched_reaction.hpp): as the RFOB gives it,
// τ_res also carries the arm's own jerk, which in a fast put climbs as steeply as the press
// (3.4–4 N·m/s in the 4 s demonstrations, before the turner touches). Matched, the torque
// before the contact only drifts, slowly, with what the paper's model leaves out (the
// off-diagonal inertia, the gravity model's error; it slows down as the turner nears the
// tray, so the drift flattens into a basin); the contact turns it up, into the press. So:
// within the history before the crossing, from the lowest point of the torque (the basin's
// floor, or the impact's dip when the turner comes down fast), the first moment at which the
// torque climbs faster than that drift — its local slope, fitted over a few samples against
// the encoders' quantisation noise. Taking the lowest point itself would report the start of
// a flat basin, tens of milliseconds before the contact; walking back from the crossing
// would stop at a ripple of the press after a fast impact.
//
// Streaming and allocation-free, so that the firmware can run it on the device as well.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include "turner/control/lag_matched_reaction.hpp"
#include "turner/robot/crane_x7.hpp"

namespace turner::task {

struct CompletionTimeParameters {
  float threshold_Nm = 1.2f;
  // +1 when pressing down on the tray makes θ2's reaction torque positive, −1 when it makes
  // it negative (it depends on the joint's angle convention).
  float press_sign = 1.0f;
  // The arm is over the tray when θ1 is beyond this angle, on the side given by its sign.
  float put_theta1_rad = -0.45f;
  // Faster than the matched torque drifts before the contact, slower than the press's first
  // climb behind the two lags [N·m/s]. In the 48 demonstrations any rate from 1.0 to 1.5
  // finds every contact within 10 ms of the pancake's touch; at 0.8 one is taken 72 ms early
  // in the drift, at 2.0 one is found 50 ms late.
  float rise_rate_Nm_s = 1.2f;
  // Samples either side of the one whose slope is fitted: 17 samples, 34 ms at 500 Hz,
  // average the encoders' quantisation steps out of the slope.
  int slope_half_window = 8;
  // θ2's observer, as the RFOB that gives τ_res has it: nominal inertia J2 [kg·m²], cut-off
  // g [rad/s] (the pseudo-differentiator's and the observer's), control period [s].
  float inertia_kgm2 = crane_x7::kJ[1];
  float cutoff_rad_s = 15.0f;
  float period_s = crane_x7::kControlPeriod_s;
};

class CompletionTimeDetector {
 public:
  explicit CompletionTimeDetector(const CompletionTimeParameters& parameters = {})
      : parameters_(parameters), reaction_(parameters.inertia_kgm2, parameters.cutoff_rad_s, parameters.period_s) {}

  // One control period's sample: θ1, θ2's pseudo-differentiated velocity and its τ_res, every
  // period from the start of the trial. Returns t_f once, at the sample that crosses the
  // threshold.
  std::optional<float> update(float time_s, float theta1_rad, float omega2_rad_s, float tau2_Nm);

  [[nodiscard]] std::optional<float> completion_time() const { return completion_time_; }
  [[nodiscard]] std::optional<float> crossing_time() const { return crossing_time_; }
  void reset();

 private:
  // 0.5 s at 500 Hz: longer than the put's rise from the contact to the threshold (at most
  // 0.42 s in the demonstrations), shorter than the swing onto the tray before it.
  static constexpr std::size_t kHistory = 250;

  [[nodiscard]] bool over_tray(float theta1_rad) const;
  // The j-th sample of the history, oldest first.
  [[nodiscard]] std::size_t index(std::size_t j) const { return (next_ + kHistory - count_ + j) % kHistory; }
  // Least-squares slope of the pressing torque around the j-th sample [N·m/s].
  [[nodiscard]] float slope_at(std::size_t j) const;
  [[nodiscard]] float onset() const;

  CompletionTimeParameters parameters_;
  control::LagMatchedReaction reaction_;
  std::array<float, kHistory> times_{};
  std::array<float, kHistory> pressing_{};
  std::size_t count_ = 0;  // samples in the history, up to kHistory
  std::size_t next_ = 0;
  std::optional<float> completion_time_;
  std::optional<float> crossing_time_;
};

}  // namespace turner::task

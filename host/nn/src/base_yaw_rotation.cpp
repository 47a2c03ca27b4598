#include "turner/nn_host/base_yaw_rotation.hpp"

#include <algorithm>
#include <cmath>

#include "turner/math/min_jerk.hpp"
#include "turner/nn/s2sm_io.hpp"

namespace turner::nn_host {
namespace {

constexpr double kStep_s = 0.02;  // the model's 50 Hz

using math::min_jerk;
using math::min_jerk_slope;

// Where the values sit in a response: θ of the learned joints, then θ̇ (θ1 is the first).
constexpr std::size_t kTheta1 = 0;
constexpr std::size_t kOmega1 = nn::kLearnedJointCount;
constexpr std::size_t kX = nn::kResponseValues;
constexpr std::size_t kY = nn::kResponseValues + 1;
constexpr std::size_t kT = nn::kResponseValues + 2;

double physical(float normalised, float lo, float hi) {
  return lo + (static_cast<double>(normalised) + 1.0) * 0.5 * (hi - lo);
}
float normalised(double value, float lo, float hi) { return static_cast<float>(2.0 * (value - lo) / (hi - lo) - 1.0); }
// A change of the physical value in normalised units.
float normalised_change(double change, float lo, float hi) { return static_cast<float>(2.0 * change / (hi - lo)); }

}  // namespace

YawProfile yaw_profile(double t_s, double completion_time_s) {
  const double u = t_s / completion_time_s;
  if (u <= 0.0 || u >= kYawFallEnd) return {0.0, 0.0};
  if (u < kYawRiseEnd) {
    const double s = u / kYawRiseEnd;
    return {min_jerk(s), min_jerk_slope(s) / (kYawRiseEnd * completion_time_s)};
  }
  if (u <= kYawFallStart) return {1.0, 0.0};
  const double s = (u - kYawFallStart) / (kYawFallEnd - kYawFallStart);
  return {1.0 - min_jerk(s), -min_jerk_slope(s) / ((kYawFallEnd - kYawFallStart) * completion_time_s)};
}

void rotate_about_base(SequenceData& s, const MinMax& m, double delta_rad) {
  if (s.inputs.cols() == 0) return;
  const double T = physical(s.inputs(kT, 0), m.input_min[kT], m.input_max[kT]);
  const double c = std::cos(delta_rad);
  const double sn = std::sin(delta_rad);
  for (Eigen::Index k = 0; k < s.inputs.cols(); ++k) {
    const double x = physical(s.inputs(kX, k), m.input_min[kX], m.input_max[kX]);
    const double y = physical(s.inputs(kY, k), m.input_min[kY], m.input_max[kY]);
    s.inputs(kX, k) = normalised(c * x - sn * y, m.input_min[kX], m.input_max[kX]);
    s.inputs(kY, k) = normalised(sn * x + c * y, m.input_min[kY], m.input_max[kY]);
    const YawProfile now = yaw_profile(static_cast<double>(k) * kStep_s, T);
    s.inputs(kTheta1, k) += normalised_change(delta_rad * now.share, m.input_min[kTheta1], m.input_max[kTheta1]);
    s.inputs(kOmega1, k) += normalised_change(delta_rad * now.rate_1_s, m.input_min[kOmega1], m.input_max[kOmega1]);
    // The targets are the responses one step later.
    const YawProfile next = yaw_profile(static_cast<double>(k + 1) * kStep_s, T);
    for (const std::size_t arm : {std::size_t{0}, nn::kResponseValues}) {
      const std::size_t theta = arm + kTheta1;
      const std::size_t omega = arm + kOmega1;
      s.targets(Eigen::Index(theta), k) +=
          normalised_change(delta_rad * next.share, m.output_min[theta], m.output_max[theta]);
      s.targets(Eigen::Index(omega), k) +=
          normalised_change(delta_rad * next.rate_1_s, m.output_min[omega], m.output_max[omega]);
    }
  }
}

}  // namespace turner::nn_host

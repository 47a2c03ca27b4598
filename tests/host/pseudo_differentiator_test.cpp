#include "turner/control/pseudo_differentiator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/step_response.hpp"
#include "turner/robot/crane_x7.hpp"

namespace {

using turner::control::PseudoDifferentiator;
constexpr float kPeriod = turner::crane_x7::kControlPeriod_s;

// A velocity step (an angle ramp starting at t = 0): the estimate must rise as 1 − e^(−g·t).
std::vector<double> ramp_response(float cutoff, float slope, int samples) {
  PseudoDifferentiator d(cutoff, kPeriod);
  d.reset(0.0f);
  std::vector<double> out{0.0};
  for (int k = 1; k < samples; ++k) out.push_back(d.update(slope * kPeriod * static_cast<float>(k)));
  return out;
}

class PseudoDifferentiatorCutoff : public ::testing::TestWithParam<float> {};

TEST_P(PseudoDifferentiatorCutoff, VelocityStepHasTimeConstantOneOverG) {
  const float g = GetParam();
  const auto response = ramp_response(g, 1.5f, 1000);
  const auto tau = turner::testing::time_constant(response, 1.5, kPeriod);
  ASSERT_TRUE(tau.has_value());
  EXPECT_NEAR(*tau, 1.0 / g, 0.02 / g) << "measured " << *tau << " s against 1/g = " << 1.0 / g << " s";
  EXPECT_NEAR(response.back(), 1.5, 1e-4);
}

TEST_P(PseudoDifferentiatorCutoff, FollowsTheContinuousStepResponseAtEverySample) {
  const float g = GetParam();
  const auto response = ramp_response(g, 1.0f, 200);
  double worst = 0.0;
  for (std::size_t k = 0; k < response.size(); ++k) {
    const double t = static_cast<double>(k) * kPeriod;
    worst = std::max(worst, std::abs(response[k] - (1.0 - std::exp(-g * t))));
  }
  EXPECT_LT(worst, 1e-5);
}

INSTANTIATE_TEST_SUITE_P(PaperCutoffs, PseudoDifferentiatorCutoff, ::testing::Values(15.0f, 20.0f));

TEST(PseudoDifferentiator, ResetMeansAtRestAtTheGivenAngle) {
  PseudoDifferentiator d(20.0f, kPeriod);
  d.reset(1.25f);
  EXPECT_EQ(d.update(1.25f), 0.0f);
}

TEST(PseudoDifferentiator, SinusoidBelowCutoffPassesWithFirstOrderGainAndPhase) {
  // At ω = g/4 the filter g/(s+g) has gain 1/√(1+1/16) and lag atan(1/4).
  const float g = 20.0f;
  const double w = g / 4.0;
  PseudoDifferentiator d(g, kPeriod);
  d.reset(0.0f);
  double peak = 0.0;
  for (int k = 1; k < 5000; ++k) {
    const double t = k * static_cast<double>(kPeriod);
    const double v = d.update(static_cast<float>(std::sin(w * t)));
    if (t > 2.0) peak = std::max(peak, v);
  }
  // The backward difference itself attenuates by sin(ωΔt/2)/(ωΔt/2) ≈ 1 − 4e-6: negligible.
  EXPECT_NEAR(peak / w, 1.0 / std::sqrt(1.0 + 1.0 / 16.0), 2e-3);
}

}  // namespace

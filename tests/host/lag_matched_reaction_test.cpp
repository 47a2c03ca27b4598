#include "turner/control/lag_matched_reaction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "support/observed_joint.hpp"
#include "turner/control/first_order_lag.hpp"
#include "turner/robot/crane_x7.hpp"

namespace {

using turner::control::FirstOrderLag;
using turner::control::LagMatchedReaction;

constexpr float kPeriod = turner::crane_x7::kControlPeriod_s;
constexpr float kInertia = 0.113f;  // θ2, Table II
constexpr float kCutoff = 15.0f;    // θ2's g

struct Trace {
  std::vector<float> tau_res;  // the RFOB's output for this joint
  std::vector<float> matched;  // the same through LagMatchedReaction
};

template <typename Acceleration, typename Reaction>
Trace observe(Acceleration acceleration, Reaction reaction, int samples) {
  LagMatchedReaction matched(kInertia, kCutoff, kPeriod);
  Trace trace;
  // Moving at −0.5 rad/s, as θ2 over the tray.
  for (const auto& s :
       turner::testing::observe_joint(kInertia, kCutoff, kPeriod, -0.5, acceleration, reaction, samples)) {
    trace.tau_res.push_back(s.tau_res);
    trace.matched.push_back(matched.update(s.omega, s.tau_res));
  }
  return trace;
}

// Steady at first, then the arm slows down and turns its deceleration round: a jerk of
// 40 rad/s³ for 0.2 s, as θ2 shows when the turner comes down over the tray.
double jerky(double t) {
  if (t < 0.1) return 0.0;
  if (t < 0.3) return -2.0;
  if (t < 0.5) return -2.0 + 40.0 * (t - 0.3);
  return 6.0;
}

// What is left is the observer's own discretisation: the encoder's difference quotient is
// the velocity half a period back, so its acceleration trails the held torque's by half a
// period, at most J·θ⃛·Δt/2 = 4.5e-3 N·m at this jerk.
constexpr float kDiscretisation_Nm = kInertia * 40.0f * kPeriod / 2.0f;

TEST(LagMatchedReaction, TheArmsOwnJerkLeavesNothing) {
  const Trace trace = observe(
      jerky, [](double) { return 0.0; }, 500);
  float raw = 0.0f, left = 0.0f;
  for (std::size_t k = 0; k < trace.tau_res.size(); ++k) {
    raw = std::max(raw, std::abs(trace.tau_res[k]));
    left = std::max(left, std::abs(trace.matched[k]));
  }
  // The RFOB's τ_res shows the jerk (towards J·θ⃛/g = 0.3 N·m) though nothing touches the arm.
  EXPECT_GT(raw, 0.2f);
  EXPECT_LT(left, kDiscretisation_Nm);
}

TEST(LagMatchedReaction, AReactionComesThroughBothLags) {
  // A reaction step while the arm moves jerkily: what comes out is the step behind two lags.
  const Trace trace = observe(
      jerky, [](double t) { return t >= 0.35 ? 0.5 : 0.0; }, 500);
  FirstOrderLag first(kCutoff, kPeriod), second(kCutoff, kPeriod);
  float worst = 0.0f;
  for (std::size_t k = 0; k < trace.matched.size(); ++k) {
    const double t = static_cast<double>(k) * static_cast<double>(kPeriod);
    const float expected = second.update(first.update(t >= 0.35 ? 0.5f : 0.0f));
    worst = std::max(worst, std::abs(trace.matched[k] - expected));
  }
  EXPECT_LT(worst, kDiscretisation_Nm);
  EXPECT_NEAR(trace.matched.back(), 0.5f, 1e-3f);
}

TEST(LagMatchedReaction, StartsAtRestOnItsFirstSample) {
  LagMatchedReaction matched(kInertia, kCutoff, kPeriod);
  EXPECT_FLOAT_EQ(matched.update(-0.5f, 0.7f), 0.7f);
  EXPECT_FLOAT_EQ(matched.update(-0.5f, 0.7f), 0.7f);
  matched.reset();
  EXPECT_FLOAT_EQ(matched.update(0.3f, -0.2f), -0.2f);
}

}  // namespace

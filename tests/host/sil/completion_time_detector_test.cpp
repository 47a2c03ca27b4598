#include "turner/task/completion_time_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "../support/observed_joint.hpp"

namespace {

using turner::task::CompletionTimeDetector;
using turner::task::CompletionTimeParameters;

constexpr float kLag_s = 0.067f;  // the observer's 1/g for θ2
// The detector reads τ_res behind a second such lag (lag_matched_reaction.hpp), so a press
// that starts at the contact climbs past the drift's rate a little after it: within this.
constexpr float kWithin_s = 0.020f + 0.0005f;  // 20 ms, and the float clock's rounding

// The observer's first-order lag applied to a contact torque that steps by `step` and then
// ramps at `rate` from x = 0 (x: time since the contact).
float lagged_press(float x, float step, float rate) {
  if (x <= 0.0f) return 0.0f;
  const float decay = std::exp(-x / kLag_s);
  return step * (1.0f - decay) + rate * (x - kLag_s * (1.0f - decay));
}

// Quantisation noise of the encoders, as a ripple of ±0.02 N·m.
float noise(float t) { return 0.02f * std::sin(400.0f * t); }

// A slow put as the demonstrations show it: the model's drift forms a flat basin, rising
// gently (0.5 N·m/s) in the 60 ms before the contact; at the contact the press turns the
// torque up steeply and it crosses the threshold about 0.3 s later.
float slow_put(float t, float contact) {
  const float drift = -0.15f + 0.5f * std::max(0.0f, t - (contact - 0.06f));
  return drift + lagged_press(t - contact, 0.3f, 4.5f) + noise(t);
}

// A fast put: the torque falls into the impact, the impact throws it up, it ripples back by
// about 0.25 N·m as the hand catches up, and only then climbs through the threshold.
float fast_put(float t, float contact) {
  const float x = t - contact;
  const float falling = x < 0.0f ? -0.6f + std::min(1.0f, 4.0f * -x) : -0.6f;
  const float ripple = -0.45f * std::exp(-(x - 0.17f) * (x - 0.17f) / (2.0f * 0.03f * 0.03f));
  return falling + lagged_press(x, 1.3f, 0.0f) + (x > 0.17f ? 6.0f * (x - 0.17f) : 0.0f) + ripple + noise(t);
}

template <typename Signal>
std::optional<float> run(CompletionTimeDetector& d, Signal signal, float press_sign = 1.0f) {
  std::optional<float> found;
  for (int k = 0; k < 2500; ++k) {
    const float t = 0.002f * static_cast<float>(k);
    // The arm at rest: τ_res is the reaction alone (the arm's own motion is the next tests').
    if (const auto r = d.update(t, -0.8f, 0.0f, press_sign * signal(t))) found = r;
  }
  return found;
}

TEST(CompletionTimeDetector, SlowPutReportsTheContactNotTheBasinOrTheCrossing) {
  CompletionTimeParameters p;
  p.press_sign = 1.0f;
  CompletionTimeDetector d(p);
  const auto found = run(d, [](float t) { return slow_put(t, 3.0f); });
  ASSERT_TRUE(found.has_value());
  ASSERT_TRUE(d.crossing_time().has_value());
  EXPECT_GT(*d.crossing_time(), 3.2f);  // the crossing itself lags the contact
  EXPECT_GE(*found, 3.0f);              // not the basin's start, 60 ms before
  EXPECT_LE(*found, 3.0f + kWithin_s);
}

TEST(CompletionTimeDetector, FastPutLooksPastTheRippleOfThePress) {
  CompletionTimeDetector d(CompletionTimeParameters{.press_sign = 1.0f});
  const auto found = run(d, [](float t) { return fast_put(t, 2.0f); });
  ASSERT_TRUE(found.has_value());
  EXPECT_GT(*d.crossing_time(), 2.25f);
  EXPECT_GE(*found, 2.0f);
  EXPECT_LE(*found, 2.0f + kWithin_s);  // not the ripple's bottom, 170 ms later
}

TEST(CompletionTimeDetector, GentlePressStartsAtItsLowestPoint) {
  CompletionTimeDetector d(CompletionTimeParameters{.press_sign = 1.0f});
  // Sinking slowly (0.1 N·m/s), then pressed at 1.1 N·m/s, never steeper than the drift
  // threshold, from 0.8 N·m (so that the lowest point is still in the half second of history
  // at the crossing).
  const auto found = run(d, [](float t) { return 0.8f + (t < 3.0f ? -0.1f * (t - 3.0f) : 1.1f * (t - 3.0f)); });
  ASSERT_TRUE(found.has_value());
  // The lowest point, where the lag turns the V round: 11 ms after its corner.
  EXPECT_GE(*found, 3.0f);
  EXPECT_LE(*found, 3.0f + kWithin_s);
}

// The arm's own jerk over the tray, then the touch. θ2 slows down and turns its deceleration
// round (40 rad/s³ for 0.2 s) just before the turner meets the tray; the RFOB's τ_res climbs
// with the jerk at up to 4 N·m/s while nothing touches, as steeply as the press (an impact of
// 0.3 N·m, then 4 N·m/s) that follows.
std::optional<float> jerk_then_press(const CompletionTimeParameters& p, float contact) {
  const auto acceleration = [contact](double t) {
    const double c = static_cast<double>(contact);
    if (t < c - 0.4) return 0.0;
    if (t < c - 0.2) return -2.0;
    if (t < c) return -2.0 + 40.0 * (t - (c - 0.2));
    return 6.0;
  };
  const auto press = [contact](double t) {
    const double x = t - static_cast<double>(contact);
    return x < 0.0 ? 0.0 : 0.3 + 4.0 * x;
  };
  CompletionTimeDetector d(p);
  std::optional<float> found;
  for (const auto& s : turner::testing::observe_joint(p.inertia_kgm2 > 0.0f ? p.inertia_kgm2 : 0.113f, p.cutoff_rad_s,
                                                      p.period_s, -0.5, acceleration, press, 1500)) {
    if (const auto r = d.update(s.time_s, -0.8f, s.omega, s.tau_res)) found = r;
  }
  return found;
}

TEST(CompletionTimeDetector, TheArmsOwnJerkBeforeTheTouchIsNotThePress) {
  CompletionTimeParameters p;
  p.press_sign = 1.0f;
  const auto found = jerk_then_press(p, 1.0f);
  ASSERT_TRUE(found.has_value());
  EXPECT_GE(*found, 1.0f);
  EXPECT_LE(*found, 1.0f + kWithin_s);
  // Reading τ_res as it is (no inertia to match the lags with), the jerk is taken for the press.
  p.inertia_kgm2 = 0.0f;
  const auto unmatched = jerk_then_press(p, 1.0f);
  ASSERT_TRUE(unmatched.has_value());
  EXPECT_LT(*unmatched, 1.0f - 0.05f);
}

TEST(CompletionTimeDetector, IgnoresTorqueOutsideThePuttingPhase) {
  CompletionTimeDetector d(CompletionTimeParameters{.press_sign = 1.0f});
  // A big torque while sliding on the plate (θ1 near 0) is not the put.
  for (int k = 0; k < 500; ++k) EXPECT_FALSE(d.update(0.002f * static_cast<float>(k), -0.1f, 0.0f, 3.0f).has_value());
  EXPECT_FALSE(d.completion_time().has_value());
}

TEST(CompletionTimeDetector, PressSignFollowsTheJointConvention) {
  CompletionTimeParameters p;
  p.press_sign = -1.0f;
  CompletionTimeDetector d(p);
  // Positive torque is lifting, not pressing, for this convention: never a put.
  EXPECT_FALSE(run(d, [](float t) { return slow_put(t, 1.0f); }).has_value());
  d.reset();
  const auto found = run(
      d, [](float t) { return slow_put(t, 1.0f); }, -1.0f);
  ASSERT_TRUE(found.has_value());
  EXPECT_GE(*found, 1.0f);
  EXPECT_LE(*found, 1.0f + kWithin_s);
}

TEST(CompletionTimeDetector, ReportsOnlyOnce) {
  CompletionTimeDetector d;
  int reports = 0;
  for (int k = 0; k < 3000; ++k) {
    const float t = 0.002f * static_cast<float>(k);
    reports += d.update(t, -0.8f, 0.0f, 2.0f).has_value() ? 1 : 0;
  }
  EXPECT_EQ(reports, 1);
}

}  // namespace

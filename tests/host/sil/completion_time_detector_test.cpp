#include "turner/task/completion_time_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace {

using turner::task::CompletionTimeDetector;
using turner::task::CompletionTimeParameters;

// A put as the observer sees it: resting torque, the impact's dip at `contact`, then a press
// rising through the threshold (the observer's first-order lag included).
float put_signal(float t, float contact) {
  if (t < contact) return 0.02f * std::sin(40.0f * t);  // encoder noise at rest
  const float x = t - contact;
  const float dip = -0.3f * x / 0.03f * std::exp(1.0f - x / 0.03f);
  const float press = 6.0f * (x - 0.067f * (1.0f - std::exp(-x / 0.067f)));
  return dip + press;
}

TEST(CompletionTimeDetector, ReportsTheOnsetOfTheRiseNotTheCrossing) {
  CompletionTimeParameters p;
  p.press_sign = 1.0f;
  p.put_theta1_rad = -0.45f;
  CompletionTimeDetector d(p);
  std::optional<float> found;
  for (int k = 0; k < 2000; ++k) {
    const float t = 0.002f * static_cast<float>(k);
    if (const auto r = d.update(t, -0.8f, put_signal(t, 2.0f))) found = r;
  }
  ASSERT_TRUE(found.has_value());
  ASSERT_TRUE(d.crossing_time().has_value());
  EXPECT_GT(*d.crossing_time(), 2.1f);         // the crossing itself lags the contact
  EXPECT_NEAR(*found, 2.0f + 0.03f, 0.012f);   // the onset is the dip's bottom, 30 ms after contact
}

TEST(CompletionTimeDetector, IgnoresTorqueOutsideThePuttingPhase) {
  CompletionTimeDetector d(CompletionTimeParameters{1.2f, 1.0f, -0.45f, 0.15f});
  // A big torque while sliding on the plate (θ1 near 0) is not the put.
  for (int k = 0; k < 500; ++k) EXPECT_FALSE(d.update(0.002f * static_cast<float>(k), -0.1f, 3.0f).has_value());
  EXPECT_FALSE(d.completion_time().has_value());
}

TEST(CompletionTimeDetector, PressSignFollowsTheJointConvention) {
  CompletionTimeParameters p;
  p.press_sign = -1.0f;
  CompletionTimeDetector d(p);
  std::optional<float> found;
  for (int k = 0; k < 2000; ++k) {
    const float t = 0.002f * static_cast<float>(k);
    // Positive torque is lifting, not pressing, for this convention: never a put.
    EXPECT_FALSE(d.update(t, -0.8f, put_signal(t, 1.0f)).has_value());
  }
  d.reset();
  for (int k = 0; k < 2000; ++k) {
    const float t = 0.002f * static_cast<float>(k);
    if (const auto r = d.update(t, -0.8f, -put_signal(t, 1.0f))) found = r;
  }
  ASSERT_TRUE(found.has_value());
  EXPECT_NEAR(*found, 1.03f, 0.012f);
}

TEST(CompletionTimeDetector, ReportsOnlyOnce) {
  CompletionTimeDetector d;
  int reports = 0;
  for (int k = 0; k < 3000; ++k) {
    const float t = 0.002f * static_cast<float>(k);
    reports += d.update(t, -0.8f, 2.0f).has_value() ? 1 : 0;
  }
  EXPECT_EQ(reports, 1);
}

}  // namespace

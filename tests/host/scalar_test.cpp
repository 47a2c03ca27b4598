#include "turner/math/scalar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(DeterministicSin, MatchesLibmWithin2e7AcrossJointAngles) {
  double worst = 0.0;
  for (int i = -1000000; i <= 1000000; ++i) {
    const float x = static_cast<float>(i) * 1.0e-5f * 10.0f;  // −10 … 10 rad, 1e-4 rad apart
    worst = std::max(worst, std::abs(static_cast<double>(turner::math::sin(x)) - std::sin(static_cast<double>(x))));
  }
  EXPECT_LT(worst, 2.0e-7);
}

TEST(DeterministicSin, StaysAccurateTo1000Rad) {
  double worst = 0.0;
  for (int i = -100000; i <= 100000; ++i) {
    const float x = static_cast<float>(i) * 0.01f;
    worst = std::max(worst, std::abs(static_cast<double>(turner::math::sin(x)) - std::sin(static_cast<double>(x))));
  }
  EXPECT_LT(worst, 2.0e-7);
}

TEST(DeterministicSin, NonFiniteAndHugeGiveNaN) {
  EXPECT_TRUE(std::isnan(turner::math::sin(NAN)));
  EXPECT_TRUE(std::isnan(turner::math::sin(INFINITY)));
  EXPECT_TRUE(std::isnan(turner::math::sin(2.0e5f)));
}

TEST(DeterministicExp, RelativeErrorBelow2e7) {
  double worst = 0.0;
  for (int i = -8000; i <= 8000; ++i) {
    const float x = static_cast<float>(i) * 0.01f;
    const double ref = std::exp(static_cast<double>(x));
    worst = std::max(worst, std::abs(static_cast<double>(turner::math::exp(x)) - ref) / ref);
  }
  EXPECT_LT(worst, 2.0e-7);
}

TEST(DeterministicExp, Limits) {
  EXPECT_EQ(turner::math::exp(-INFINITY), 0.0f);
  EXPECT_TRUE(std::isinf(turner::math::exp(100.0f)));
  EXPECT_EQ(turner::math::exp(-100.0f), 0.0f);
  EXPECT_TRUE(std::isnan(turner::math::exp(NAN)));
}

}  // namespace

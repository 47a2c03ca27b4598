#include "turner/control/disturbance_observer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "support/step_response.hpp"
#include "turner/robot/crane_x7.hpp"

namespace {

using turner::control::DisturbanceObserver;
constexpr float kPeriod = turner::crane_x7::kControlPeriod_s;

// A pure inertia under a held motor torque and a disturbance that steps at t = 0; its
// velocity is sampled exactly, so the only dynamics left are the observer's own.
std::vector<double> step_estimate(float inertia, float cutoff, float disturbance, bool random_torque) {
  DisturbanceObserver dob(inertia, cutoff, kPeriod);
  dob.reset(0.0f, 0.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> torque(-1.0f, 1.0f);
  double omega = 0.0;
  std::vector<double> estimate{0.0};
  for (int k = 0; k < 1000; ++k) {
    const float applied = random_torque ? torque(rng) : 0.3f;
    omega += static_cast<double>(kPeriod) * (applied - disturbance) / inertia;  // held over the period
    estimate.push_back(dob.update(static_cast<float>(omega), applied));
  }
  return estimate;
}

struct Case {
  float inertia;
  float cutoff;
};

class DisturbanceObserverJoint : public ::testing::TestWithParam<Case> {};

TEST_P(DisturbanceObserverJoint, StepHasTimeConstantOneOverG) {
  const auto [inertia, g] = GetParam();
  for (const bool random_torque : {false, true}) {
    const auto estimate = step_estimate(inertia, g, 0.5f, random_torque);
    const auto tau = turner::testing::time_constant(estimate, 0.5, kPeriod);
    ASSERT_TRUE(tau.has_value());
    EXPECT_NEAR(*tau, 1.0 / g, 0.02 / g) << "J = " << inertia << ", measured " << *tau << " s";
    EXPECT_NEAR(estimate.back(), 0.5, 1e-3);
  }
}

// Every joint of Table II with its cut-off.
INSTANTIATE_TEST_SUITE_P(PaperJoints, DisturbanceObserverJoint,
                         ::testing::Values(Case{0.012f, 15.0f}, Case{0.113f, 15.0f}, Case{0.012f, 20.0f},
                                           Case{0.040f, 20.0f}, Case{0.006f, 20.0f}, Case{0.007f, 20.0f}));

}  // namespace

// The turn about the base used to augment the demonstrations: δ's profile over a task, and
// what a turned sequence holds in physical units.
#include "turner/nn_host/base_yaw_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "turner/nn/s2sm_io.hpp"

namespace {

using namespace turner::nn_host;
using turner::nn::kInputs;
using turner::nn::kOutputs;
using turner::nn::kResponseValues;

constexpr std::size_t kOmega1 = turner::nn::kLearnedJointCount;

TEST(BaseYawRotation, TheTurnRisesOverTheReachHoldsWhereTheObjectIsAndIsGoneByThePut) {
  const double T = 8.0;
  EXPECT_EQ(yaw_profile(0.0, T).share, 0.0);
  EXPECT_DOUBLE_EQ(yaw_profile(0.2 * T, T).share, 1.0);
  EXPECT_DOUBLE_EQ(yaw_profile(0.4 * T, T).share, 1.0);
  EXPECT_DOUBLE_EQ(yaw_profile(0.6 * T, T).share, 1.0);
  EXPECT_EQ(yaw_profile(0.85 * T, T).share, 0.0);
  EXPECT_EQ(yaw_profile(T, T).share, 0.0);
  // The rate is the share's derivative: integrated from the start, it gives the share back.
  for (const double u : {0.1, 0.2, 0.5, 0.7, 0.85}) {
    double integral = 0.0;
    const double dt = 1e-4;
    for (double t = 0.0; t < u * T - dt / 2; t += dt) integral += yaw_profile(t + dt / 2, T).rate_1_s * dt;
    EXPECT_NEAR(integral, yaw_profile(u * T, T).share, 1e-5) << u;
  }
  EXPECT_LT(yaw_profile(0.7 * T, T).rate_1_s, 0.0);
}

// A sequence with every value at the middle of its range but θ1, θ̇1 and the commands.
struct Example {
  MinMax m;
  SequenceData s;
};

Example example(double T_s) {
  Example e;
  for (std::size_t i = 0; i < kInputs; ++i) e.m.input_min[i] = -2.0f, e.m.input_max[i] = 2.0f;
  for (std::size_t i = 0; i < kOutputs; ++i) e.m.output_min[i] = -1.0f, e.m.output_max[i] = 3.0f;
  e.m.input_min[kResponseValues + 2] = 0.0f;
  e.m.input_max[kResponseValues + 2] = 20.0f;
  const auto steps = static_cast<Eigen::Index>(T_s / 0.02);
  e.s.inputs = Eigen::MatrixXf::Constant(kInputs, steps, 0.0f);
  e.s.targets = Eigen::MatrixXf::Constant(kOutputs, steps, 0.0f);
  // x = 0.5 m, y = 0.05 m, T in physical units through the ranges above.
  e.s.inputs.row(kResponseValues).setConstant(0.25f);
  e.s.inputs.row(kResponseValues + 1).setConstant(0.025f);
  e.s.inputs.row(kResponseValues + 2).setConstant(static_cast<float>(2.0 * T_s / 20.0 - 1.0));
  return e;
}

TEST(BaseYawRotation, ATurnedSequenceHoldsTheTurnedArmAndCommandAndNothingElseChanges) {
  const double T = 6.0;
  Example e = example(T);
  const SequenceData before = e.s;
  const double delta = 0.1;
  rotate_about_base(e.s, e.m, delta);
  for (Eigen::Index k = 0; k < e.s.inputs.cols(); ++k) {
    const double t = 0.02 * static_cast<double>(k);
    const YawProfile now = yaw_profile(t, T);
    const YawProfile next = yaw_profile(t + 0.02, T);
    // Inputs span 4 (normalised 2 per unit), outputs 4 as well.
    EXPECT_NEAR(e.s.inputs(0, k), 0.5 * delta * now.share, 1e-6);
    EXPECT_NEAR(e.s.inputs(Eigen::Index(kOmega1), k), 0.5 * delta * now.rate_1_s, 1e-6);
    for (const std::size_t arm : {std::size_t{0}, kResponseValues}) {
      EXPECT_NEAR(e.s.targets(Eigen::Index(arm), k), 0.5 * delta * next.share, 1e-6);
      EXPECT_NEAR(e.s.targets(Eigen::Index(arm + kOmega1), k), 0.5 * delta * next.rate_1_s, 1e-6);
    }
    const double x = 2.0 * e.s.inputs(kResponseValues, k);
    const double y = 2.0 * e.s.inputs(kResponseValues + 1, k);
    EXPECT_NEAR(x, 0.5 * std::cos(delta) - 0.05 * std::sin(delta), 1e-6);
    EXPECT_NEAR(y, 0.5 * std::sin(delta) + 0.05 * std::cos(delta), 1e-6);
    EXPECT_NEAR(std::hypot(x, y), std::hypot(0.5, 0.05), 1e-6);
    for (std::size_t i = 1; i < kResponseValues; ++i) {
      if (i != kOmega1) {
        EXPECT_EQ(e.s.inputs(Eigen::Index(i), k), before.inputs(Eigen::Index(i), k)) << i;
      }
    }
    EXPECT_EQ(e.s.inputs(kResponseValues + 2, k), before.inputs(kResponseValues + 2, k));
    for (std::size_t i = 0; i < kOutputs; ++i) {
      const bool turned = i % kResponseValues == 0 || i % kResponseValues == kOmega1;
      if (!turned) {
        EXPECT_EQ(e.s.targets(Eigen::Index(i), k), before.targets(Eigen::Index(i), k)) << i;
      }
    }
  }
  // Turned back, it is the sequence it was.
  rotate_about_base(e.s, e.m, -delta);
  EXPECT_LT((e.s.inputs - before.inputs).cwiseAbs().maxCoeff(), 1e-5f);
  EXPECT_LT((e.s.targets - before.targets).cwiseAbs().maxCoeff(), 1e-5f);
}

}  // namespace

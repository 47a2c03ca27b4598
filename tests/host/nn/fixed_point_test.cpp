// The fixed-point path: tables, integer kernels and saturation, its agreement with the
// float path, and slicing that changes nothing but when the work is done.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "random_model.hpp"
#include "turner/nn/activation_tables.hpp"
#include "turner/nn/fixed_point.hpp"
#include "turner/nn/int8_rows.hpp"
#include "turner/nn/sliced_step.hpp"
#include "turner/nn_host/evaluation.hpp"
#include "turner/nn_host/loaded_model.hpp"

namespace {

using namespace turner;
using namespace turner::nn::fixed;

TEST(ActivationTables, WithinTheirInterpolationBoundOverEveryInput) {
  double sigmoid_error = 0.0, tanh_error = 0.0;
  for (int code = -32768; code <= 32767; ++code) {
    const double x = code / 4096.0;
    const auto x_q12 = static_cast<std::int16_t>(code);
    sigmoid_error = std::max(sigmoid_error, std::abs(sigmoid_q15(x_q12) / 32768.0 - 1.0 / (1.0 + std::exp(-x))));
    tanh_error = std::max(tanh_error, std::abs(tanh_q15(x_q12) / 32768.0 - std::tanh(x)));
  }
  std::printf("table error over all Q3.12 inputs: sigmoid %.2e, tanh %.2e\n", sigmoid_error, tanh_error);
  // Interpolation bound plus the rounding of table and output.
  EXPECT_LT(sigmoid_error, 1.2e-5 + 3e-5);
  EXPECT_LT(tanh_error, 9.4e-5 + 3e-5);
  EXPECT_EQ(sigmoid_q15(0), 16384);
  EXPECT_EQ(tanh_q15(0), 0);
}

TEST(FixedPoint, SaturatesInsteadOfWrapping) {
  EXPECT_EQ(multiply_q15(-32768, -32768), 32767);
  EXPECT_EQ(rescale(30000, 12, 15), 32767);
  EXPECT_EQ(rescale(-30000, 12, 15), -32768);
  EXPECT_EQ(saturate16(std::int64_t{1} << 40), 32767);
  EXPECT_EQ(rescale(3, 13, 12), 2);    // 1.5 rounds half up
  EXPECT_EQ(rescale(-3, 13, 12), -1);  // −1.5 rounds half up too
  EXPECT_EQ(requantize(1 << 20, 1 << 30, 40), 1024);
}

TEST(Int8Rows, InterleavedDotProductsEqualPlainSums) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> w(-127, 127), x(-32768, 32767);
  constexpr std::size_t kColumns = 512;  // the capacity's widest row
  std::vector<std::int8_t> plain(4 * kColumns), packed(4 * kColumns), single(kColumns);
  std::vector<std::int16_t> a(kColumns);
  for (auto& v : plain) v = static_cast<std::int8_t>(w(rng));
  for (auto& v : a) v = static_cast<std::int16_t>(x(rng));
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t c = 0; c < kColumns; ++c) packed[interleaved_offset(4, r, c)] = plain[r * kColumns + c];
  }
  for (std::size_t c = 0; c < kColumns; ++c) single[interleaved_offset(1, 0, c)] = plain[c];
  std::int32_t acc[4];
  dot_rows4(packed.data(), a.data(), kColumns, acc);
  for (std::size_t r = 0; r < 4; ++r) {
    std::int64_t sum = 0;
    for (std::size_t c = 0; c < kColumns; ++c) sum += plain[r * kColumns + c] * a[c];
    EXPECT_EQ(acc[r], sum);
  }
  std::int64_t sum0 = 0;
  for (std::size_t c = 0; c < kColumns; ++c) sum0 += plain[c] * a[c];
  EXPECT_EQ(dot_row(single.data(), a.data(), kColumns), sum0);

  // The extreme the no-overflow bound allows.
  std::fill(single.begin(), single.end(), std::int8_t{-127});
  std::fill(a.begin(), a.end(), std::int16_t{-32768});
  EXPECT_EQ(dot_row(single.data(), a.data(), kColumns), std::int64_t{512} * 127 * 32768);
}

class FixedVsFloat : public ::testing::Test {
 protected:
  const nn_host::Parameters<float> p = nn_host::test_models::parameters(3, 32, 9);
  const std::vector<nn_host::Sequence> calibration = nn_host::test_models::random_walks(6, 200, 2);
  const std::vector<nn_host::Sequence> check = nn_host::test_models::random_walks(4, 300, 3);
  nn_host::LoadedModel float_model{nn_host::test_models::float_blob(p, calibration)};
  nn_host::LoadedModel fixed_model{nn_host::test_models::int8_blob(p, calibration)};
};

TEST_F(FixedVsFloat, OutputsAgreeWithinOnePercentOfTheRange) {
  const nn_host::ErrorStats e = nn_host::agreement(fixed_model, float_model, check);
  std::printf("3 x 32, untrained weights, %zu outputs: max |fixed - float| %.2e, RMS %.2e (normalised units)\n",
              e.count, e.max, e.rms());
  EXPECT_LT(e.max, 1e-2);
  EXPECT_LT(e.rms(), 2e-3);
}

TEST_F(FixedVsFloat, SlicedStepsGiveTheSameBits) {
  const auto view = nn::parse_model_blob(fixed_model.bytes());
  ASSERT_TRUE(view);
  nn::FixedLstm<3, 32> whole, sliced;
  ASSERT_FALSE(whole.bind(*view));
  ASSERT_FALSE(sliced.bind(*view));
  nn::SlicedStep<nn::FixedLstmCore> step(sliced);
  const std::uint32_t budget = nn::budget_for_ticks(view->dims, 10);
  for (std::size_t k = 0; k < check[0].steps(); ++k) {
    const auto expected = nn::run_step(whole, check[0].input(k));
    step.start(check[0].input(k));
    std::size_t ticks = 0;
    while (!step.done()) {
      EXPECT_LE(step.run(budget), budget);
      ++ticks;
    }
    EXPECT_LE(ticks, 10u);
    ASSERT_TRUE(std::equal(expected.begin(), expected.end(), sliced.output().begin())) << "step " << k;
  }
}

TEST_F(FixedVsFloat, TinyBudgetsStillFinishAPieceAtATime) {
  const auto view = nn::parse_model_blob(float_model.bytes());
  ASSERT_TRUE(view);
  nn::FloatLstm<3, 32> engine;
  ASSERT_FALSE(engine.bind(*view));
  nn::SlicedStep<nn::FloatLstmCore> step(engine);
  step.start(check[0].input(0));
  std::size_t ticks = 0;
  while (!step.done()) {
    EXPECT_LE(step.run(1), nn::largest_piece_macs(view->dims));
    ++ticks;
  }
  EXPECT_EQ(ticks, 3u * 32u + 1u);  // one unit per tick, then the output layer
}

}  // namespace

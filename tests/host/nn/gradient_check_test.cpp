// Backpropagation through time, the S2SM feedback included, against central finite
// differences in double precision, parameter group by parameter group, with the sequences
// weighted alike and not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include "turner/nn_host/bptt.hpp"

namespace {

using namespace turner::nn_host;

std::vector<SequenceData> random_sequences(const NetShape& shape, std::initializer_list<int> lengths) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<SequenceData> out;
  for (const int n : lengths) {
    SequenceData s;
    s.inputs = Eigen::MatrixXf::NullaryExpr(static_cast<Eigen::Index>(shape.inputs), n, [&] { return u(rng); });
    s.targets = Eigen::MatrixXf::NullaryExpr(static_cast<Eigen::Index>(shape.outputs), n, [&] { return u(rng); });
    out.push_back(std::move(s));
  }
  return out;
}

struct GroupError {
  std::string name;
  double relative;  // ‖analytic − numeric‖ / (‖analytic‖ + ‖numeric‖)
  double norm;
};

std::vector<GroupError> check(const NetShape& shape, double feedback, bool equal_sequences) {
  const auto sequences = random_sequences(shape, {7, 5, 4, 4});
  std::vector<const SequenceData*> pointers;
  for (const auto& s : sequences) pointers.push_back(&s);
  const Batch<double> batch = make_batch<double>(pointers, equal_sequences ? mean_steps(pointers) : 0.0);
  const double scale = 1.0 / static_cast<double>(batch.values);

  Parameters<double> p(shape);
  initialise(p, 3);
  Bptt<double> bptt;
  Parameters<double> analytic(shape);
  bptt.forward(p, batch, feedback);
  bptt.backward(p, batch, feedback, scale, analytic);

  std::vector<GroupError> errors;
  for (const auto& group : p.groups()) {
    double diff2 = 0.0, a2 = 0.0, n2 = 0.0;
    for (std::size_t k = group.offset; k < group.offset + group.size; ++k) {
      const double saved = p.flat()[k];
      const double h = 1e-6;
      p.flat()[k] = saved + h;
      const double up = scale * bptt.forward(p, batch, feedback);
      p.flat()[k] = saved - h;
      const double down = scale * bptt.forward(p, batch, feedback);
      p.flat()[k] = saved;
      const double numeric = (up - down) / (2 * h);
      const double a = analytic.flat()[k];
      diff2 += (a - numeric) * (a - numeric);
      a2 += a * a;
      n2 += numeric * numeric;
    }
    errors.push_back({group.name, std::sqrt(diff2) / (std::sqrt(a2) + std::sqrt(n2)), std::sqrt(a2)});
  }
  return errors;
}

class GradientCheck : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(GradientCheck, EveryParameterGroupMatchesFiniteDifferences) {
  const NetShape shape{.inputs = 5, .outputs = 6, .fed_back = 3, .layers = 3, .units = 4};
  const auto [feedback, equal_sequences] = GetParam();
  double worst = 0.0;
  std::string worst_group;
  for (const GroupError& e : check(shape, feedback, equal_sequences)) {
    SCOPED_TRACE(e.name);
    EXPECT_GT(e.norm, 1e-6) << "the group's gradient vanishes, so the check would prove nothing";
    EXPECT_LT(e.relative, 1e-4);
    if (e.relative > worst) {
      worst = e.relative;
      worst_group = e.name;
    }
  }
  std::printf("feedback %.1f%s: largest relative error %.2e (%s) over %zu parameter groups\n", feedback,
              equal_sequences ? ", sequences weighted alike" : "", worst, worst_group.c_str(), 3 * shape.layers + 2);
}

// Teacher forcing, a mix, and pure S2SM feedback; each with the sequences weighted alike.
INSTANTIATE_TEST_SUITE_P(Feedback, GradientCheck,
                         ::testing::Combine(::testing::Values(0.0, 0.6, 1.0), ::testing::Bool()));

// Weighted alike, a batch's loss is each sequence's own sum of squared errors over its
// length, times the batch's mean length: every sequence's mean squared error counts the same.
TEST(EqualSequences, EachSequenceCountsByItsMeanSquaredError) {
  const NetShape shape{.inputs = 5, .outputs = 6, .fed_back = 3, .layers = 2, .units = 4};
  const auto sequences = random_sequences(shape, {9, 6, 3});
  std::vector<const SequenceData*> pointers;
  for (const auto& s : sequences) pointers.push_back(&s);
  Parameters<double> p(shape);
  initialise(p, 5);
  Bptt<double> bptt;
  const double reference = mean_steps(pointers);
  EXPECT_DOUBLE_EQ(reference, 6.0);
  double expected = 0.0, unweighted = 0.0;
  for (const SequenceData* s : pointers) {
    const double own = bptt.forward(p, make_batch<double>({s}), 0.6);
    expected += own * reference / static_cast<double>(s->inputs.cols());
    unweighted += own;
  }
  EXPECT_NEAR(bptt.forward(p, make_batch<double>(pointers, reference), 0.6), expected, 1e-9 * expected);
  EXPECT_NEAR(bptt.forward(p, make_batch<double>(pointers), 0.6), unweighted, 1e-9 * unweighted);
  EXPECT_GT(std::abs(expected - unweighted), 1e-3 * unweighted) << "the weights changed nothing: the check is empty";
}

}  // namespace

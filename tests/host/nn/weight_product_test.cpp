// The training's weight products give Eigen's bits exactly, whatever the shape: training runs
// (and the self-supervised runs built on them) stay reproducible from one build to the next.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>

#include "turner/nn_host/weight_product.hpp"

namespace {

using namespace turner::nn_host;

template <typename S>
using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

template <typename S>
Matrix<S> random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
  std::normal_distribution<S> d;
  Matrix<S> m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = d(rng);
  }
  return m;
}

// Every variant the training uses, on column blocks inside larger matrices as BPTT passes them.
template <typename S>
::testing::AssertionResult same_bits_as_eigen(Eigen::Index rows, Eigen::Index depth, Eigen::Index cols,
                                              std::mt19937& rng) {
  const Matrix<S> w = random_matrix<S>(rows, depth, rng);
  const Eigen::Map<const Matrix<S>> w_map(w.data(), rows, depth);
  const Matrix<S> x = random_matrix<S>(depth, cols + 3, rng);
  const Matrix<S> start = random_matrix<S>(rows, cols + 5, rng);
  const auto in = x.middleCols(1, cols);
  for (const bool accumulate : {false, true}) {
    Matrix<S> eigen = start, ours = start;
    if (accumulate) {
      eigen.middleCols(2, cols).noalias() += w * in;
    } else {
      eigen.middleCols(2, cols).noalias() = w * in;
    }
    weight_product(w_map, in, ours.middleCols(2, cols), accumulate);
    if (eigen != ours) return ::testing::AssertionFailure() << (accumulate ? "+= " : "= ") << "W·X";
  }
  // The backward pass's products: Wᵀ · X, read from a column-major copy of Wᵀ.
  const Matrix<S> v = random_matrix<S>(depth, rows, rng);
  const Eigen::Map<const Matrix<S>> v_map(v.data(), depth, rows);
  const Matrix<S> v_t = v.transpose();
  Matrix<S> eigen = start, ours = start;
  eigen.middleCols(2, cols).noalias() = v_map.transpose() * in;
  transposed_weight_product(v_map, v_t, in, ours.middleCols(2, cols), false);
  if (eigen != ours) return ::testing::AssertionFailure() << "Wᵀ·X";
  return ::testing::AssertionSuccess();
}

template <typename S>
void check_shapes() {
  std::mt19937 rng(7);
  // Rows: the embedded (4 × 128) and paper (4 × 200) gate rows, the narrow output and input
  // rows, and rows that end in each of Eigen's tiles; columns from a matrix-vector product
  // up to a whole mini-batch.
  for (const Eigen::Index rows : {8, 16, 24, 32, 48, 64, 128, 200, 256, 512, 800}) {
    for (const Eigen::Index depth : {1, 7, 9, 21, 128, 200, 512, 1000}) {
      for (const Eigen::Index cols : {1, 2, 3, 4, 5, 6, 7, 12, 13, 25}) {
        EXPECT_TRUE(same_bits_as_eigen<S>(rows, depth, cols, rng)) << rows << " × " << depth << " × " << cols;
      }
    }
  }
}

TEST(WeightProduct, GivesEigensBitsInSinglePrecision) { check_shapes<float>(); }

TEST(WeightProduct, GivesEigensBitsInDoublePrecision) { check_shapes<double>(); }

}  // namespace

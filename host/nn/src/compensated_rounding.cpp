#include "turner/nn_host/compensated_rounding.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace turner::nn_host {

CompensatedRounding::CompensatedRounding(const Eigen::MatrixXd& second_moment, double damping) {
  const Eigen::Index n = second_moment.rows();
  order_.resize(static_cast<std::size_t>(n));
  std::iota(order_.begin(), order_.end(), Eigen::Index{0});
  std::stable_sort(order_.begin(), order_.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return second_moment(a, a) > second_moment(b, b); });
  Eigen::MatrixXd ordered(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) ordered(i, j) = second_moment(order_[std::size_t(i)], order_[std::size_t(j)]);
  }
  const double mean_diagonal = n > 0 ? ordered.diagonal().mean() : 0.0;
  // All-zero inputs (an untrained or unexercised net): plain rounding.
  ordered.diagonal().array() += mean_diagonal > 0.0 ? damping * mean_diagonal : 1.0;
  const Eigen::MatrixXd inverse = ordered.inverse();
  upper_ = inverse.llt().matrixU();
}

std::vector<std::int32_t> CompensatedRounding::round_row(std::vector<double> w, const std::vector<double>& step,
                                                         std::int32_t max_code) const {
  const std::size_t n = order_.size();
  std::vector<std::int32_t> codes(n, 0);
  const double limit = max_code;
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<std::size_t>(order_[k]);
    const double code = std::clamp(std::round(w[c] / step[c]), -limit, limit);
    codes[c] = static_cast<std::int32_t>(code);
    const auto ki = static_cast<Eigen::Index>(k);
    const double error = (w[c] - code * step[c]) / upper_(ki, ki);
    for (std::size_t later = k + 1; later < n; ++later) {
      w[static_cast<std::size_t>(order_[later])] -= error * upper_(ki, static_cast<Eigen::Index>(later));
    }
  }
  return codes;
}

}  // namespace turner::nn_host

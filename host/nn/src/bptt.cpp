#include "turner/nn_host/bptt.hpp"

#include "turner/nn_host/weight_product.hpp"

namespace turner::nn_host {
namespace {

// Weight gradients are summed over this many steps at once: one product with B · 8 inner
// columns runs far faster than eight with B.
constexpr std::size_t kChunkSteps = 8;

using Eigen::Index;

Index idx(std::size_t v) { return static_cast<Index>(v); }

// Sums are taken column by column and element by element in a fixed order: Eigen's
// vectorised reductions split the work by the destination's memory alignment, which would
// make results differ between otherwise identical runs.
template <typename Vector, typename Block>
void add_column_sums(Vector&& sum, const Block& m) {
  for (Index c = 0; c < m.cols(); ++c) sum += m.col(c);
}

// Σ over columns of weight(c) · (squared column norm); weights empty: all 1.
template <typename Block, typename Weights>
double sum_of_squares(const Block& m, const Weights& weights) {
  double s = 0.0;
  for (Index c = 0; c < m.cols(); ++c) {
    double column = 0.0;
    for (Index r = 0; r < m.rows(); ++r) column += static_cast<double>(m(r, c)) * static_cast<double>(m(r, c));
    s += weights.size() == 0 ? column : static_cast<double>(weights(c)) * column;
  }
  return s;
}

}  // namespace

template <typename S>
S Bptt<S>::forward(const Parameters<S>& p, const Batch<S>& batch, S feedback) {
  const NetShape& shape = p.shape();
  const Index B = idx(batch.columns), T = idx(batch.steps), H = idx(shape.units);
  const Index F = idx(shape.fed_back);
  const std::size_t L = shape.layers;
  h_.resize(L);
  c_.resize(L);
  gates_.resize(L);
  for (std::size_t l = 0; l < L; ++l) {
    h_[l].setZero(H, (T + 1) * B);
    c_[l].setZero(H, (T + 1) * B);
    gates_[l].resize(4 * H, T * B);
  }
  x0_.setZero(idx(shape.inputs), T * B);
  y_.setZero(idx(shape.outputs), T * B);
  z_.resize(4 * H, B);
  dy_.resize(idx(shape.outputs), B);

  double sse = 0;
  for (Index t = 0; t < T; ++t) {
    const Index n = idx(batch.active[static_cast<std::size_t>(t)]);
    const Index col = t * B;
    x0_.middleCols(col, n) = batch.inputs.middleCols(col, n);
    if (t > 0 && feedback != S(0)) {
      x0_.block(0, col, F, n) =
          feedback * y_.block(0, col - B, F, n) + (S(1) - feedback) * batch.inputs.block(0, col, F, n);
    }
    for (std::size_t l = 0; l < L; ++l) {
      auto z = z_.leftCols(n);
      if (l == 0) {
        weight_product(p.wx(l), x0_.middleCols(col, n), z, false);
      } else {
        weight_product(p.wx(l), h_[l - 1].middleCols(col + B, n), z, false);
      }
      weight_product(p.wh(l), h_[l].middleCols(col, n), z, true);
      z.colwise() += p.b(l);
      auto g = gates_[l].middleCols(col, n);
      g.topRows(2 * H) = z.topRows(2 * H).array().logistic();  // i, f
      g.middleRows(2 * H, H) = z.middleRows(2 * H, H).array().tanh();
      g.bottomRows(H) = z.bottomRows(H).array().logistic();  // o
      auto c_now = c_[l].middleCols(col + B, n);
      c_now =
          g.middleRows(H, H).cwiseProduct(c_[l].middleCols(col, n)) + g.topRows(H).cwiseProduct(g.middleRows(2 * H, H));
      h_[l].middleCols(col + B, n) = g.bottomRows(H).cwiseProduct(c_now.array().tanh().matrix());
    }
    auto y = y_.middleCols(col, n);
    y.noalias() = p.wy() * h_[L - 1].middleCols(col + B, n);
    y.colwise() += p.by();
    dy_.leftCols(n) = y - batch.targets.middleCols(col, n);
    sse += sum_of_squares(dy_.leftCols(n), batch.weights);
  }
  return static_cast<S>(sse);
}

template <typename S>
void Bptt<S>::backward(const Parameters<S>& p, const Batch<S>& batch, S feedback, S loss_scale, Parameters<S>& grad,
                       bool through_feedback) {
  const NetShape& shape = p.shape();
  const Index B = idx(batch.columns), T = idx(batch.steps), H = idx(shape.units);
  const Index F = idx(shape.fed_back);
  const std::size_t L = shape.layers;
  dh_next_.resize(L);
  dc_next_.resize(L);
  dz_.resize(L);
  wh_t_.resize(L);
  wx_t_.resize(L);
  for (std::size_t l = 0; l < L; ++l) {
    wh_t_[l] = p.wh(l).transpose();
    if (l > 0) wx_t_[l] = p.wx(l).transpose();
    dh_next_[l].setZero(H, B);
    dc_next_[l].setZero(H, B);
    dz_[l].setZero(4 * H, idx(kChunkSteps) * B);
  }
  dy_fed_back_.setZero(F, B);
  dy_.resize(idx(shape.outputs), B);
  dh_.resize(H, B);
  dx_.resize(idx(shape.inputs), B);
  tanh_c_.resize(H, B);
  dc_.resize(H, B);

  std::size_t chunk_end = static_cast<std::size_t>(T);
  for (Index t = T - 1; t >= 0; --t) {
    const Index n = idx(batch.active[static_cast<std::size_t>(t)]);
    const Index col = t * B;
    const std::size_t chunk_first = static_cast<std::size_t>(t) / kChunkSteps * kChunkSteps;
    const Index slot = (t - idx(chunk_first)) * B;

    auto dy = dy_.leftCols(n);
    dy = (S(2) * loss_scale) * (y_.middleCols(col, n) - batch.targets.middleCols(col, n));
    if (batch.weights.size() != 0) dy.array().rowwise() *= batch.weights.head(n).array();
    dy.topRows(F) += dy_fed_back_.leftCols(n);
    grad.wy().noalias() += dy * h_[L - 1].middleCols(col + B, n).transpose();
    add_column_sums(grad.by(), dy);
    auto dh = dh_.leftCols(n);
    dh.noalias() = p.wy().transpose() * dy;

    for (std::size_t l = L; l-- > 0;) {
      dh += dh_next_[l].leftCols(n);
      const auto g = gates_[l].middleCols(col, n);
      const auto i = g.topRows(H).array();
      const auto f = g.middleRows(H, H).array();
      const auto gg = g.middleRows(2 * H, H).array();
      const auto o = g.bottomRows(H).array();
      const auto c_prev = c_[l].middleCols(col, n).array();
      auto tc = tanh_c_.leftCols(n).array();
      tc = c_[l].middleCols(col + B, n).array().tanh();
      auto dc = dc_.leftCols(n).array();
      dc = dh.array() * o * (S(1) - tc.square()) + dc_next_[l].leftCols(n).array();
      auto dz = dz_[l].middleCols(slot, n);
      dz.topRows(H).array() = dc * gg * i * (S(1) - i);
      dz.middleRows(H, H).array() = dc * c_prev * f * (S(1) - f);
      dz.middleRows(2 * H, H).array() = dc * i * (S(1) - gg.square());
      dz.bottomRows(H).array() = dh.array() * tc * o * (S(1) - o);
      dc_next_[l].leftCols(n).array() = dc * f;
      transposed_weight_product(p.wh(l), wh_t_[l], dz, dh_next_[l].leftCols(n), false);
      if (l > 0) {
        transposed_weight_product(p.wx(l), wx_t_[l], dz, dh, false);
      } else if (t > 0 && feedback != S(0) && through_feedback) {
        auto dx = dx_.leftCols(n);
        dx.noalias() = p.wx(0).transpose() * dz;
        dy_fed_back_.leftCols(n) = feedback * dx.topRows(F);
      }
    }
    if (static_cast<std::size_t>(t) == chunk_first) {
      flush_weight_gradients(p, batch, chunk_first, chunk_end, grad);
      chunk_end = chunk_first;
    }
  }
}

template <typename S>
void Bptt<S>::flush_weight_gradients(const Parameters<S>& p, const Batch<S>& batch, std::size_t first_step,
                                     std::size_t end_step, Parameters<S>& grad) {
  const Index B = idx(batch.columns);
  const Index count = idx(end_step - first_step) * B;
  const Index col = idx(first_step) * B;
  for (std::size_t l = 0; l < p.shape().layers; ++l) {
    const auto dz = dz_[l].leftCols(count);
    if (l == 0) {
      grad.wx(l).noalias() += dz * x0_.middleCols(col, count).transpose();
    } else {
      grad.wx(l).noalias() += dz * h_[l - 1].middleCols(col + B, count).transpose();
    }
    grad.wh(l).noalias() += dz * h_[l].middleCols(col, count).transpose();
    add_column_sums(grad.b(l), dz);
    dz_[l].setZero();
  }
}

template class Bptt<float>;
template class Bptt<double>;

}  // namespace turner::nn_host

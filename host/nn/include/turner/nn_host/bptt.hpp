// Forward pass and backpropagation through time of the S2SM network over one batch.
//
// Autoregressive, as the S2SM model of Sec. V-A: from step 1 on, the follower part of the
// input is the model's own prediction of it from the step before, mixed with the recorded
// value as  x_f(t) = α ŷ_f(t−1) + (1 − α) x_f(t)  (α = feedback; 1 is pure S2SM, 0 teacher
// forcing). The gradient flows through the fed-back prediction too, so the loss sees how
// its own errors compound over the sequence: what makes the model robust to the covariate
// shift of running on its own outputs. Step 0 always takes the recorded response.
//
// Loss: the sum of squared errors over all valid target values, each sequence's weighted by
// the batch's weight for it (batch.hpp; none: all 1); backward() scales it (by 1 / values for
// the MSE of a whole mini-batch split across threads).
//
// Memory, kept between batches: per layer h and c for steps+1 columns of B and the four
// gates for steps × B, plus the layer-0 inputs and the predictions: about
// (6H·L + inputs + outputs) · steps · B scalars.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "turner/nn_host/batch.hpp"
#include "turner/nn_host/parameters.hpp"

namespace turner::nn_host {

template <typename S>
class Bptt {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  // Returns the sum of squared errors.
  S forward(const Parameters<S>& p, const Batch<S>& batch, S feedback);

  // After forward() on the same arguments: grad += loss_scale · ∂(sum of squared errors)/∂θ.
  // through_feedback = false treats the fed-back predictions as given inputs (no gradient
  // along the feedback path).
  void backward(const Parameters<S>& p, const Batch<S>& batch, S feedback, S loss_scale, Parameters<S>& grad,
                bool through_feedback = true);

  // ŷ of the last forward(): outputs × (steps · B).
  [[nodiscard]] const Matrix& predictions() const { return y_; }
  // c and h of layer l in the last forward(): H × (steps + 1) · B, column block 0 the
  // initial state; and the layer-0 inputs as used, inputs × steps · B. For calibration.
  [[nodiscard]] const Matrix& cells(std::size_t layer) const { return c_[layer]; }
  [[nodiscard]] const Matrix& hidden(std::size_t layer) const { return h_[layer]; }
  [[nodiscard]] const Matrix& inputs() const { return x0_; }

 private:
  void flush_weight_gradients(const Parameters<S>& p, const Batch<S>& batch, std::size_t first_step,
                              std::size_t end_step, Parameters<S>& grad);

  std::vector<Matrix> h_;      // per layer: H × (steps + 1)·B, block 0 the initial zero state
  std::vector<Matrix> c_;      // per layer: same
  std::vector<Matrix> gates_;  // per layer: 4H × steps·B, after σ / tanh
  Matrix x0_;                  // layer-0 inputs as used (with feedback)
  Matrix y_;                   // predictions
  Matrix z_;                   // 4H × B work

  // backward
  std::vector<Matrix> dh_next_, dc_next_;  // per layer: gradient from step t+1, H × B
  std::vector<Matrix> dz_;                 // per layer: pre-activation gradients of a chunk of steps
  Matrix dy_, dy_fed_back_, dh_, dx_, tanh_c_, dc_;
  // Column-major copies of each layer's W_hᵀ and W_xᵀ (from layer 1), made once per backward
  // pass, so that the products of every step read them in place (weight_product.hpp).
  std::vector<Matrix> wh_t_, wx_t_;
};

}  // namespace turner::nn_host

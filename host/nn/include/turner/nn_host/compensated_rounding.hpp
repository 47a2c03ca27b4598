// Rounding weight rows to a grid so that what a row computes on inputs like the calibration
// data stays close, not each weight on its own (GPTQ: Frantar et al., "GPTQ: Accurate
// Post-Training Quantization for Generative Pre-trained Transformers", ICLR 2023): the
// columns are rounded one at a time, those with the most input energy first, and each
// rounding error is spread over the columns not yet rounded through the inverse of the
// inputs' second-moment matrix, so that later columns make up for it.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace turner::nn_host {

class CompensatedRounding {
 public:
  // second_moment: E[v vᵀ] of the inputs v the rows multiply, on the calibration data.
  // damping: added to its diagonal as a fraction of the diagonal's mean; keeps the inverse
  // well conditioned (inputs that never vary, or vary together) and the compensation mild.
  CompensatedRounding(const Eigen::MatrixXd& second_moment, double damping);

  // Codes of one row: w[c] ≈ codes[c] · step[c], |codes[c]| ≤ max_code.
  [[nodiscard]] std::vector<std::int32_t> round_row(std::vector<double> w, const std::vector<double>& step,
                                                    std::int32_t max_code) const;

 private:
  std::vector<Eigen::Index> order_;  // columns by decreasing E[v_c²]
  Eigen::MatrixXd upper_;            // upper Cholesky factor of the damped inverse, in that order
};

}  // namespace turner::nn_host

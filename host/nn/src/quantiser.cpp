#include "turner/nn_host/quantiser.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "turner/nn/fixed_point.hpp"
#include "turner/nn/int8_rows.hpp"
#include "turner/nn_host/bptt.hpp"

namespace turner::nn_host {
namespace {

namespace fx = nn::fixed;

struct RowMultiplier {
  std::int32_t multiplier;
  std::uint8_t shift;
};

// m · 2^−shift = value, m in [2^30, 2^31).
RowMultiplier to_multiplier(double value) {
  int exponent = 0;
  const double fraction = std::frexp(value, &exponent);
  auto m = static_cast<std::int64_t>(std::llround(fraction * 2147483648.0));
  if (m == 2147483648ll) {
    m /= 2;
    ++exponent;
  }
  const int shift = 31 - exponent;
  if (shift < fx::kMinShift) {
    throw std::invalid_argument(fmt::format(
        "a weight row is too large to quantise (scale {} per step): the model diverged; retrain it", value));
  }
  if (shift > fx::kMaxShift) {
    return {static_cast<std::int32_t>(std::llround(std::ldexp(value, fx::kMaxShift))), fx::kMaxShift};
  }
  return {static_cast<std::int32_t>(m), static_cast<std::uint8_t>(shift)};
}

std::int8_t quantise(double w, double scale) {
  const double q = std::round(w / scale);
  return static_cast<std::int8_t>(std::clamp(q, -double(fx::kWeightMax), double(fx::kWeightMax)));
}

std::uint32_t integer_bits_for(double magnitude) {
  std::uint32_t bits = 0;
  while (std::ldexp(1.0, static_cast<int>(bits)) <= magnitude) ++bits;
  return bits;
}

}  // namespace

Calibration calibrate(const Parameters<float>& p, const std::vector<SequenceData>& training) {
  Calibration c;
  c.max_abs_cell.assign(p.shape().layers, 0.0f);
  Bptt<float> bptt;
  constexpr std::size_t kBatch = 100;
  for (std::size_t first = 0; first < training.size(); first += kBatch) {
    std::vector<const SequenceData*> batch;
    for (std::size_t i = first; i < std::min(training.size(), first + kBatch); ++i) {
      batch.push_back(&training[i]);
      c.max_abs_input = std::max(c.max_abs_input, training[i].inputs.cwiseAbs().maxCoeff());
    }
    bptt.forward(p, make_batch<float>(batch), 0.0f);
    for (std::size_t l = 0; l < p.shape().layers; ++l) {
      c.max_abs_cell[l] = std::max(c.max_abs_cell[l], bptt.cells(l).cwiseAbs().maxCoeff());
    }
  }
  return c;
}

FixedFormats choose_formats(const Calibration& c) {
  FixedFormats f;
  constexpr std::uint32_t kMaxHeadroomLog2 = 4;
  f.input_headroom_log2 = std::clamp<std::uint32_t>(integer_bits_for(c.max_abs_input), 1, kMaxHeadroomLog2);
  for (const float cell : c.max_abs_cell) {
    const std::uint32_t integer_bits = integer_bits_for(1.25 * cell);
    f.cell_frac_bits.push_back(static_cast<std::uint32_t>(
        std::clamp<int>(15 - static_cast<int>(integer_bits), fx::kMinCellFracBits, fx::kMaxCellFracBits)));
  }
  return f;
}

std::vector<std::uint8_t> export_int8_blob(const Parameters<float>& p, const MinMax& normalisation,
                                           const BlobProvenance& provenance, const FixedFormats& formats,
                                           const std::vector<std::array<float, nn::kInputs>>& test_inputs) {
  const NetShape& s = p.shape();
  const nn::ModelDims dims{static_cast<std::uint32_t>(s.layers), static_cast<std::uint32_t>(s.units)};
  BlobWriter w({nn::blob::Scheme::int8_rows, dims, formats.input_headroom_log2, 0.0f, provenance}, normalisation,
               test_inputs);
  const std::size_t H = s.units;
  const double input_gain = std::ldexp(1.0, static_cast<int>(formats.input_headroom_log2));
  std::vector<double> row;
  for (std::size_t l = 0; l < s.layers; ++l) {
    const nn::blob::LayerLayout& at = w.layout().layers[l];
    const std::size_t in = s.layer_inputs(l), columns = in + H;
    w.put<std::uint32_t>(at.cell_frac_bits, 0, formats.cell_frac_bits[l]);
    for (std::size_t j = 0; j < H; ++j) {
      for (std::size_t g = 0; g < nn::kGates; ++g) {
        const std::size_t blob_row = nn::blob::gate_row(j, g);
        const auto trained = static_cast<Eigen::Index>(g * H + j);
        // Layer-0 inputs arrive divided by 2^k: their weights carry the factor.
        row.clear();
        for (std::size_t c = 0; c < in; ++c) row.push_back((l == 0 ? input_gain : 1.0) * p.wx(l)(trained, Eigen::Index(c)));
        for (std::size_t c = 0; c < H; ++c) row.push_back(p.wh(l)(trained, Eigen::Index(c)));
        double largest = 0.0;
        for (const double v : row) largest = std::max(largest, std::abs(v));
        const double scale = largest > 0.0 ? largest / fx::kWeightMax : 1.0;
        for (std::size_t c = 0; c < columns; ++c) {
          w.put(at.weights, j * nn::kGates * columns + fx::interleaved_offset(nn::kGates, g, c), quantise(row[c], scale));
        }
        // acc · scale / 2^15 is the pre-activation; in Q3.12 that is acc · scale / 8.
        const RowMultiplier m = to_multiplier(scale / 8.0);
        w.put(at.multiplier, blob_row, m.multiplier);
        w.put(at.shift, blob_row, m.shift);
        const double bias_q12 = std::round(std::ldexp(static_cast<double>(p.b(l)(trained)), fx::kGateFracBits));
        w.put(at.bias, blob_row, static_cast<std::int32_t>(std::clamp(bias_q12, -2147483648.0, 2147483647.0)));
      }
    }
  }
  for (std::size_t k = 0; k < nn::kOutputs; ++k) {
    double largest = 0.0;
    for (std::size_t j = 0; j < H; ++j) largest = std::max(largest, std::abs(double(p.wy()(Eigen::Index(k), Eigen::Index(j)))));
    const double scale = largest > 0.0 ? largest / fx::kWeightMax : 1.0;
    for (std::size_t j = 0; j < H; ++j) {
      w.put(w.layout().output_weights, k * H + fx::interleaved_offset(1, 0, j),
            quantise(p.wy()(Eigen::Index(k), Eigen::Index(j)), scale));
    }
    w.put(w.layout().output_scale, k, static_cast<float>(scale / 32768.0));
    w.put(w.layout().output_bias, k, p.by()(Eigen::Index(k)));
  }
  return w.finish();
}

}  // namespace turner::nn_host

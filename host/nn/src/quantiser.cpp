#include "turner/nn_host/quantiser.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "turner/nn/fixed_point.hpp"
#include "turner/nn/int8_rows.hpp"
#include "turner/nn_host/bptt.hpp"
#include "turner/nn_host/compensated_rounding.hpp"
#include "turner/nn_host/float_export.hpp"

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

std::uint32_t integer_bits_for(double magnitude) {
  std::uint32_t bits = 0;
  while (std::ldexp(1.0, static_cast<int>(bits)) <= magnitude) ++bits;
  return bits;
}

}  // namespace

Calibration calibrate(const Parameters<float>& p, const std::vector<SequenceData>& training) {
  const NetShape& shape = p.shape();
  Calibration c;
  c.max_abs_cell.assign(shape.layers, 0.0f);
  for (std::size_t l = 0; l < shape.layers; ++l) {
    const auto columns_l = static_cast<Eigen::Index>(shape.layer_inputs(l) + shape.units);
    c.mean_columns.push_back(Eigen::VectorXd::Zero(columns_l));
    c.second_moments.push_back(Eigen::MatrixXd::Zero(columns_l, columns_l));
  }
  const auto H = static_cast<Eigen::Index>(shape.units);
  c.top_second_moment = Eigen::MatrixXd::Zero(H, H);
  double columns = 0.0;
  Bptt<float> bptt;
  constexpr std::size_t kBatch = 100;
  for (std::size_t first = 0; first < training.size(); first += kBatch) {
    std::vector<const SequenceData*> sequences;
    for (std::size_t i = first; i < std::min(training.size(), first + kBatch); ++i) {
      sequences.push_back(&training[i]);
      c.max_abs_input = std::max(c.max_abs_input, training[i].inputs.cwiseAbs().maxCoeff());
    }
    const Batch<float> batch = make_batch<float>(sequences);
    bptt.forward(p, batch, 0.0f);
    const auto B = static_cast<Eigen::Index>(batch.columns);
    for (std::size_t t = 0; t < batch.steps; ++t) {
      const auto n = static_cast<Eigen::Index>(batch.active[t]);
      const Eigen::Index col = static_cast<Eigen::Index>(t) * B;
      for (std::size_t l = 0; l < shape.layers; ++l) {
        Eigen::VectorXd& mean = c.mean_columns[l];
        const Eigen::Index in = static_cast<Eigen::Index>(shape.layer_inputs(l));
        const auto x = l == 0 ? bptt.inputs().middleCols(col, n) : bptt.hidden(l - 1).middleCols(col + B, n);
        Eigen::MatrixXd v(mean.size(), n);
        v.topRows(in) = x.cast<double>();
        v.bottomRows(mean.size() - in) = bptt.hidden(l).middleCols(col, n).cast<double>();
        mean += v.rowwise().sum();
        c.second_moments[l].noalias() += v * v.transpose();
      }
      const Eigen::MatrixXd top = bptt.hidden(shape.layers - 1).middleCols(col + B, n).cast<double>();
      c.top_second_moment.noalias() += top * top.transpose();
      columns += static_cast<double>(n);
    }
    for (std::size_t l = 0; l < shape.layers; ++l) {
      c.max_abs_cell[l] = std::max(c.max_abs_cell[l], bptt.cells(l).cwiseAbs().maxCoeff());
    }
  }
  for (Eigen::VectorXd& mean : c.mean_columns) mean /= columns;
  for (Eigen::MatrixXd& m : c.second_moments) m /= columns;
  c.top_second_moment /= columns;
  return c;
}

FixedFormats choose_formats(const Calibration& c) {
  FixedFormats f;
  constexpr std::uint32_t kMaxHeadroomLog2 = 4;
  f.input_headroom_log2 = std::clamp<std::uint32_t>(integer_bits_for(2.0 * c.max_abs_input), 1, kMaxHeadroomLog2);
  for (const float cell : c.max_abs_cell) {
    const std::uint32_t integer_bits = integer_bits_for(1.25 * cell);
    f.cell_frac_bits.push_back(static_cast<std::uint32_t>(
        std::clamp<int>(15 - static_cast<int>(integer_bits), fx::kMinCellFracBits, fx::kMaxCellFracBits)));
  }
  return f;
}

namespace {

// max |w| / 127 of a row part's weights as applied to inputs stored ×1/gain.
double part_scale(const std::vector<double>& weights, std::size_t first, std::size_t end, double gain) {
  double largest = 0.0;
  for (std::size_t c = first; c < end; ++c) largest = std::max(largest, std::abs(weights[c] * gain));
  return largest > 0.0 ? largest / fx::kWeightMax : 1.0;
}

}  // namespace

std::vector<std::uint8_t> export_int8_blob(const Parameters<float>& p, const MinMax& normalisation,
                                           const BlobProvenance& provenance, const FixedFormats& formats,
                                           const Calibration& calibration,
                                           const std::vector<std::array<float, nn::kInputs>>& test_inputs) {
  const NetShape& s = p.shape();
  const nn::ModelDims dims{static_cast<std::uint32_t>(s.layers), static_cast<std::uint32_t>(s.units)};
  BlobWriter w({nn::blob::Scheme::int8_rows, dims, formats.input_headroom_log2, 0.0f, provenance}, normalisation,
               test_inputs);
  const std::size_t H = s.units;
  // Layer-0 inputs arrive divided by 2^k: their weights carry the factor.
  const double input_gain = std::ldexp(1.0, static_cast<int>(formats.input_headroom_log2));
  for (std::size_t l = 0; l < s.layers; ++l) {
    const nn::blob::LayerLayout& at = w.layout().layers[l];
    const std::size_t in = s.layer_inputs(l);
    const Eigen::VectorXd& means = calibration.mean_columns[l];
    const CompensatedRounding rounding(calibration.second_moments[l], formats.rounding_damping);
    const double gain = l == 0 ? input_gain : 1.0;
    w.put<std::uint32_t>(at.cell_frac_bits, 0, formats.cell_frac_bits[l]);
    for (std::size_t j = 0; j < H; ++j) {
      const std::size_t block = j * nn::kGates * (in + H);
      for (std::size_t g = 0; g < nn::kGates; ++g) {
        const std::size_t blob_row = nn::blob::gate_row(j, g);
        const auto trained = static_cast<Eigen::Index>(g * H + j);
        std::vector<double> row(in + H);
        for (std::size_t c = 0; c < in; ++c) row[c] = p.wx(l)(trained, Eigen::Index(c));
        for (std::size_t c = 0; c < H; ++c) row[in + c] = p.wh(l)(trained, Eigen::Index(c));
        // Codes count steps of the stored inputs (x / gain): scale / gain in real units.
        const double scale_x = part_scale(row, 0, in, gain), scale_h = part_scale(row, in, in + H, 1.0);
        std::vector<double> step(in + H, scale_h);
        std::fill_n(step.begin(), in, scale_x / gain);
        const std::vector<std::int32_t> codes = rounding.round_row(row, step, fx::kWeightMax);
        double mean_error = 0.0;
        for (std::size_t c = 0; c < in + H; ++c) {
          mean_error += (row[c] - codes[c] * step[c]) * means(static_cast<Eigen::Index>(c));
        }
        for (std::size_t c = 0; c < in; ++c) {
          w.put(at.weights, block + fx::interleaved_offset(nn::kGates, g, c), static_cast<std::int8_t>(codes[c]));
        }
        for (std::size_t c = 0; c < H; ++c) {
          w.put(at.weights, block + nn::kGates * in + fx::interleaved_offset(nn::kGates, g, c),
                static_cast<std::int8_t>(codes[in + c]));
        }
        // acc · scale / 2^15 is the pre-activation; in Q3.12 that is acc · scale / 8.
        const RowMultiplier mx = to_multiplier(scale_x / 8.0), mh = to_multiplier(scale_h / 8.0);
        w.put(at.multiplier_x, blob_row, mx.multiplier);
        w.put(at.shift_x, blob_row, mx.shift);
        w.put(at.multiplier_h, blob_row, mh.multiplier);
        w.put(at.shift_h, blob_row, mh.shift);
        const double bias = static_cast<double>(p.b(l)(trained)) + mean_error;
        const double bias_q12 = std::round(std::ldexp(bias, fx::kGateFracBits));
        if (std::abs(bias_q12) > fx::kMaxBiasQ12) {
          throw std::invalid_argument(
              fmt::format("a gate bias of {} is beyond the format's ±4096: the model diverged; retrain it", bias));
        }
        w.put(at.bias, blob_row, static_cast<std::int32_t>(bias_q12));
      }
    }
  }
  const CompensatedRounding output_rounding(calibration.top_second_moment, formats.rounding_damping);
  for (std::size_t k = 0; k < nn::kOutputs; ++k) {
    std::vector<double> row(H);
    for (std::size_t j = 0; j < H; ++j) row[j] = p.wy()(Eigen::Index(k), Eigen::Index(j));
    const double scale = part_scale(row, 0, H, 1.0);
    const std::vector<std::int32_t> codes =
        output_rounding.round_row(row, std::vector<double>(H, scale), fx::kWeightMax);
    for (std::size_t j = 0; j < H; ++j) {
      w.put(w.layout().output_weights, k * H + fx::interleaved_offset(1, 0, j), static_cast<std::int8_t>(codes[j]));
    }
    w.put(w.layout().output_scale, k, static_cast<float>(scale / 32768.0));
    w.put(w.layout().output_bias, k, p.by()(Eigen::Index(k)));
  }
  return w.finish();
}

}  // namespace turner::nn_host

namespace turner::nn_host {

Quantised quantise(const nn::ModelView& v, const std::string& model_name, const TrainingData& data) {
  if (v.scheme != nn::blob::Scheme::float32) {
    throw std::invalid_argument(model_name + " is already quantised: give the float model that `turner train` wrote");
  }
  if (data.hash != v.provenance.dataset_hash) {
    throw std::invalid_argument(
        fmt::format("{} was trained on data with hash {:016x}, these demonstrations hash to {:016x}: calibrate on the "
                    "demonstrations the model was trained on",
                    model_name, v.provenance.dataset_hash, data.hash));
  }
  Quantised q;
  const Parameters<float> p = import_float_parameters(v);
  q.calibration = calibrate(p, data.training_normalised);
  q.formats = choose_formats(q.calibration);
  const BlobProvenance provenance{v.provenance.dataset_hash, v.provenance.seed, v.provenance.epochs,
                                  v.provenance.validation_loss, v.provenance.source.data()};
  q.blob = export_int8_blob(p, import_normalisation(v), provenance, q.formats, q.calibration, self_test_inputs(data));
  return q;
}

}  // namespace turner::nn_host

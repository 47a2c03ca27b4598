#include "turner/nn_host/float_export.hpp"

namespace turner::nn_host {
namespace {

nn::ModelDims dims_of(const NetShape& s) {
  return {static_cast<std::uint32_t>(s.layers), static_cast<std::uint32_t>(s.units)};
}

}  // namespace

std::vector<std::uint8_t> export_float_blob(const Parameters<float>& p, const MinMax& normalisation,
                                            const BlobProvenance& provenance,
                                            const std::vector<std::array<float, nn::kInputs>>& test_inputs) {
  const NetShape& s = p.shape();
  BlobWriter w({nn::blob::Scheme::float32, dims_of(s), 0, kFloatSelfTestTolerance, provenance}, normalisation,
               test_inputs);
  const std::size_t H = s.units;
  for (std::size_t l = 0; l < s.layers; ++l) {
    const nn::blob::LayerLayout& at = w.layout().layers[l];
    const std::size_t in = s.layer_inputs(l), columns = in + H;
    for (std::size_t j = 0; j < H; ++j) {
      for (std::size_t g = 0; g < nn::kGates; ++g) {
        const std::size_t row = nn::blob::gate_row(j, g);
        const auto trained = static_cast<Eigen::Index>(g * H + j);
        w.put(at.bias, row, p.b(l)(trained));
        for (std::size_t c = 0; c < in; ++c) w.put(at.weights, row * columns + c, p.wx(l)(trained, Eigen::Index(c)));
        for (std::size_t c = 0; c < H; ++c)
          w.put(at.weights, row * columns + in + c, p.wh(l)(trained, Eigen::Index(c)));
      }
    }
  }
  for (std::size_t k = 0; k < nn::kOutputs; ++k) {
    w.put(w.layout().output_bias, k, p.by()(Eigen::Index(k)));
    for (std::size_t j = 0; j < H; ++j)
      w.put(w.layout().output_weights, k * H + j, p.wy()(Eigen::Index(k), Eigen::Index(j)));
  }
  return w.finish();
}

Parameters<float> import_float_parameters(const nn::ModelView& v) {
  const NetShape s = NetShape::s2sm(v.dims.layers, v.dims.units);
  Parameters<float> p(s);
  const std::size_t H = s.units;
  for (std::size_t l = 0; l < s.layers; ++l) {
    const nn::LayerView& layer = v.layers[l];
    const std::size_t in = s.layer_inputs(l), columns = in + H;
    for (std::size_t j = 0; j < H; ++j) {
      for (std::size_t g = 0; g < nn::kGates; ++g) {
        const std::size_t row = nn::blob::gate_row(j, g);
        const auto trained = static_cast<Eigen::Index>(g * H + j);
        p.b(l)(trained) = layer.bias[row];
        for (std::size_t c = 0; c < in; ++c) p.wx(l)(trained, Eigen::Index(c)) = layer.weights[row * columns + c];
        for (std::size_t c = 0; c < H; ++c) p.wh(l)(trained, Eigen::Index(c)) = layer.weights[row * columns + in + c];
      }
    }
  }
  for (std::size_t k = 0; k < nn::kOutputs; ++k) {
    p.by()(Eigen::Index(k)) = v.output.bias[k];
    for (std::size_t j = 0; j < H; ++j) p.wy()(Eigen::Index(k), Eigen::Index(j)) = v.output.weights[k * H + j];
  }
  return p;
}

MinMax import_normalisation(const nn::ModelView& v) {
  MinMax m;
  for (std::size_t i = 0; i < nn::kInputs; ++i) {
    m.input_min[i] = v.normalisation.input_min[i];
    m.input_max[i] = v.normalisation.input_max[i];
  }
  for (std::size_t i = 0; i < nn::kOutputs; ++i) {
    m.output_min[i] = v.normalisation.output_min[i];
    m.output_max[i] = v.normalisation.output_max[i];
  }
  return m;
}

}  // namespace turner::nn_host

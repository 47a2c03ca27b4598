// The trainable parameters of the S2SM network in one flat array (what Adam and checkpoints
// work on), with matrix views per layer. Gate rows are in blocks [i; f; g; o] of H rows
// each; the blob exporter reorders them unit by unit.
//   LSTM layer l:  z = W_x x + W_h h_{t−1} + b        (4H × in_l, 4H × H, 4H)
//   output:        y = W_y h^{(L)}_t + b_y             (outputs × H, outputs)
// The shape is general (any input and output count) so that gradient checks can use small
// networks; the S2SM model is shape s2sm(layers, units).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "turner/nn/model_dims.hpp"

namespace turner::nn_host {

struct NetShape {
  std::size_t inputs = nn::kInputs;
  std::size_t outputs = nn::kOutputs;
  std::size_t fed_back = nn::kFedBackOutputs;  // outputs [0, fed_back) feed inputs [0, fed_back)
  std::size_t layers = 2;
  std::size_t units = 64;

  static NetShape s2sm(std::size_t layers, std::size_t units) {
    return {nn::kInputs, nn::kOutputs, nn::kFedBackOutputs, layers, units};
  }
  [[nodiscard]] std::size_t layer_inputs(std::size_t l) const { return l == 0 ? inputs : units; }
  [[nodiscard]] std::size_t gate_rows() const { return 4 * units; }
  bool operator==(const NetShape&) const = default;
};

template <typename S>
class Parameters {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<Matrix>;
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  using VectorMap = Eigen::Map<Vector>;
  using ConstVectorMap = Eigen::Map<const Vector>;

  struct Group {
    std::string name;
    std::size_t offset;
    std::size_t size;
  };

  Parameters() = default;
  explicit Parameters(const NetShape& shape) : shape_(shape) {
    std::size_t at = 0;
    for (std::size_t l = 0; l < shape.layers; ++l) {
      const Layer layer{at, at + shape.gate_rows() * shape.layer_inputs(l),
                        at + shape.gate_rows() * (shape.layer_inputs(l) + shape.units)};
      layers_.push_back(layer);
      at = layer.b + shape.gate_rows();
    }
    wy_ = at;
    by_ = wy_ + shape.outputs * shape.units;
    data_.assign(by_ + shape.outputs, S(0));
  }

  [[nodiscard]] const NetShape& shape() const { return shape_; }
  [[nodiscard]] std::size_t size() const { return data_.size(); }
  std::span<S> flat() { return data_; }
  [[nodiscard]] std::span<const S> flat() const { return data_; }

  MatrixMap wx(std::size_t l) { return {at(layers_[l].wx), rows(), cols_x(l)}; }
  MatrixMap wh(std::size_t l) { return {at(layers_[l].wh), rows(), Eigen::Index(shape_.units)}; }
  VectorMap b(std::size_t l) { return {at(layers_[l].b), rows()}; }
  MatrixMap wy() { return {at(wy_), Eigen::Index(shape_.outputs), Eigen::Index(shape_.units)}; }
  VectorMap by() { return {at(by_), Eigen::Index(shape_.outputs)}; }
  [[nodiscard]] ConstMatrixMap wx(std::size_t l) const { return {at(layers_[l].wx), rows(), cols_x(l)}; }
  [[nodiscard]] ConstMatrixMap wh(std::size_t l) const {
    return {at(layers_[l].wh), rows(), Eigen::Index(shape_.units)};
  }
  [[nodiscard]] ConstVectorMap b(std::size_t l) const { return {at(layers_[l].b), rows()}; }
  [[nodiscard]] ConstMatrixMap wy() const {
    return {at(wy_), Eigen::Index(shape_.outputs), Eigen::Index(shape_.units)};
  }
  [[nodiscard]] ConstVectorMap by() const { return {at(by_), Eigen::Index(shape_.outputs)}; }

  // Named parameter groups, for gradient checks and reports.
  [[nodiscard]] std::vector<Group> groups() const {
    std::vector<Group> g;
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      const std::string layer = "layer " + std::to_string(l + 1);
      g.push_back({layer + " W_x", layers_[l].wx, layers_[l].wh - layers_[l].wx});
      g.push_back({layer + " W_h", layers_[l].wh, layers_[l].b - layers_[l].wh});
      g.push_back({layer + " b", layers_[l].b, shape_.gate_rows()});
    }
    g.push_back({"output W_y", wy_, by_ - wy_});
    g.push_back({"output b_y", by_, shape_.outputs});
    return g;
  }

  template <typename T>
  [[nodiscard]] Parameters<T> cast() const {
    Parameters<T> p(shape_);
    for (std::size_t i = 0; i < data_.size(); ++i) p.flat()[i] = static_cast<T>(data_[i]);
    return p;
  }

  void set_zero() { std::fill(data_.begin(), data_.end(), S(0)); }

 private:
  struct Layer {
    std::size_t wx, wh, b;
  };
  S* at(std::size_t offset) { return data_.data() + offset; }
  [[nodiscard]] const S* at(std::size_t offset) const { return data_.data() + offset; }
  [[nodiscard]] Eigen::Index rows() const { return Eigen::Index(shape_.gate_rows()); }
  [[nodiscard]] Eigen::Index cols_x(std::size_t l) const { return Eigen::Index(shape_.layer_inputs(l)); }

  NetShape shape_{};
  std::vector<Layer> layers_;
  std::size_t wy_ = 0;
  std::size_t by_ = 0;
  std::vector<S> data_;
};

// Uniform in ±1/√H as PyTorch initialises LSTMs, with the forget-gate bias at 1 so that
// early in training the cell keeps its state and gradients reach far back in time.
template <typename S>
void initialise(Parameters<S>& p, std::uint64_t seed);

}  // namespace turner::nn_host

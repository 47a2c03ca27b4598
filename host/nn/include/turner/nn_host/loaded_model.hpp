// A model blob loaded on the host: the bytes, their parsed view, and the inference path its
// scheme needs (the same freestanding code the firmware runs), at the format's full
// capacity.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "turner/nn/fixed_lstm.hpp"
#include "turner/nn/float_lstm.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/nn/self_test.hpp"

namespace turner::nn_host {

class LoadedModel {
 public:
  // Throws std::invalid_argument with the parser's message when the blob is refused.
  explicit LoadedModel(std::vector<std::uint8_t> bytes);
  static LoadedModel from_file(const std::string& path);

  [[nodiscard]] const nn::ModelView& view() const { return view_; }
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return bytes_; }

  void reset();
  std::span<const float, nn::kOutputs> step(std::span<const float, nn::kInputs> input);
  [[nodiscard]] std::span<const float, nn::kOutputs> output_normalised() const;
  nn::SelfTestResult self_test();

 private:
  using FloatEngine = nn::FloatLstm<nn::kMaxLayers, nn::kMaxUnits>;
  using FixedEngine = nn::FixedLstm<nn::kMaxLayers, nn::kMaxUnits>;
  std::vector<std::uint8_t> bytes_;
  nn::ModelView view_{};
  std::unique_ptr<FloatEngine> float_;
  std::unique_ptr<FixedEngine> fixed_;
};

}  // namespace turner::nn_host

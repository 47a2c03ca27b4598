#include "turner/nn_host/loaded_model.hpp"

#include <stdexcept>

#include "turner/nn_host/byte_io.hpp"

namespace turner::nn_host {

LoadedModel::LoadedModel(std::vector<std::uint8_t> bytes) : bytes_(std::move(bytes)) {
  const auto parsed = nn::parse_model_blob(bytes_);
  if (!parsed) {
    char text[256];
    nn::blob::describe(parsed.error(), text);
    throw std::invalid_argument(text);
  }
  view_ = *parsed;
  if (view_.scheme == nn::blob::Scheme::float32) {
    float_ = std::make_unique<FloatEngine>();
    if (const auto e = float_->bind(view_)) throw std::invalid_argument(nn::describe(*e));
  } else {
    fixed_ = std::make_unique<FixedEngine>();
    if (const auto e = fixed_->bind(view_)) throw std::invalid_argument(nn::describe(*e));
  }
}

LoadedModel LoadedModel::from_file(const std::string& path) {
  try {
    return LoadedModel(read_file(path));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

void LoadedModel::reset() {
  if (float_) float_->reset();
  if (fixed_) fixed_->reset();
}

std::span<const float, nn::kOutputs> LoadedModel::step(std::span<const float, nn::kInputs> input) {
  return float_ ? nn::run_step(*float_, input) : nn::run_step(*fixed_, input);
}

std::span<const float, nn::kOutputs> LoadedModel::output_normalised() const {
  return float_ ? float_->output_normalised() : fixed_->output_normalised();
}

nn::SelfTestResult LoadedModel::self_test() {
  return float_ ? nn::run_self_test(*float_, view_) : nn::run_self_test(*fixed_, view_);
}

}  // namespace turner::nn_host

#include "turner/nn_host/blob_writer.hpp"

#include <fmt/core.h>

#include <stdexcept>

#include "turner/codec/crc32.hpp"
#include "turner/nn_host/loaded_model.hpp"

namespace turner::nn_host {

namespace h = nn::blob::header;

BlobWriter::BlobWriter(const BlobHeader& header, const MinMax& n,
                       const std::vector<std::array<float, nn::kInputs>>& test_inputs)
    : test_steps_(static_cast<std::uint32_t>(test_inputs.size())) {
  if (!header.dims.within_capacity()) {
    throw std::invalid_argument(fmt::format(
        "a model of {} layers × {} units does not fit the blob format: 1-{} layers of 4-{} units, multiples of 4",
        header.dims.layers, header.dims.units, nn::kMaxLayers, nn::kMaxUnits));
  }
  if (test_steps_ > nn::blob::kMaxTestSteps) throw std::invalid_argument("too many self-test steps");
  layout_ = nn::blob::layout(header.dims, header.scheme, test_steps_);
  bytes_.assign(layout_.total, 0);
  put<std::uint32_t>(h::kMagic, 0, nn::blob::kMagic);
  put<std::uint32_t>(h::kVersion, 0, nn::blob::kFormatVersion);
  put<std::uint32_t>(h::kTotalBytes, 0, static_cast<std::uint32_t>(layout_.total));
  put<std::uint32_t>(h::kScheme, 0, static_cast<std::uint32_t>(header.scheme));
  put<std::uint32_t>(h::kLayers, 0, header.dims.layers);
  put<std::uint32_t>(h::kUnits, 0, header.dims.units);
  put<std::uint32_t>(h::kInputs, 0, nn::kInputs);
  put<std::uint32_t>(h::kOutputs, 0, nn::kOutputs);
  put<std::uint32_t>(h::kFedBackOutputs, 0, nn::kFedBackOutputs);
  put<std::uint32_t>(h::kInputHeadroomLog2, 0, header.input_headroom_log2);
  put<std::uint64_t>(h::kDatasetHash, 0, header.provenance.dataset_hash);
  put<std::uint64_t>(h::kSeed, 0, header.provenance.seed);
  put<std::uint32_t>(h::kEpochs, 0, header.provenance.epochs);
  put<float>(h::kValidationLoss, 0, header.provenance.validation_loss);
  put<std::uint32_t>(h::kTestSteps, 0, test_steps_);
  put<float>(h::kTestTolerance, 0, header.test_tolerance);
  const std::string& source = header.provenance.source;
  std::memcpy(bytes_.data() + h::kSource, source.data(), std::min(source.size(), nn::blob::kSourceChars));
  for (std::size_t i = 0; i < nn::kInputs; ++i) {
    put(layout_.input_min, i, n.input_min[i]);
    put(layout_.input_max, i, n.input_max[i]);
  }
  for (std::size_t i = 0; i < nn::kOutputs; ++i) {
    put(layout_.output_min, i, n.output_min[i]);
    put(layout_.output_max, i, n.output_max[i]);
  }
  for (std::size_t t = 0; t < test_inputs.size(); ++t) {
    for (std::size_t i = 0; i < nn::kInputs; ++i) put(layout_.test_inputs, t * nn::kInputs + i, test_inputs[t][i]);
  }
}

void BlobWriter::seal() {
  const std::span<const std::uint8_t> body(bytes_.data(), layout_.crc);
  put<std::uint32_t>(layout_.crc, 0, codec::crc32(body));
}

std::vector<std::uint8_t> BlobWriter::finish() {
  seal();
  std::vector<std::array<float, nn::kOutputs>> expected;
  {
    LoadedModel model(bytes_);
    model.reset();
    for (std::size_t t = 0; t < test_steps_; ++t) {
      std::array<float, nn::kInputs> input;
      for (std::size_t i = 0; i < nn::kInputs; ++i) input[i] = model.view().test.inputs[t * nn::kInputs + i];
      const auto out = model.step(input);
      expected.emplace_back();
      std::copy(out.begin(), out.end(), expected.back().begin());
    }
  }
  for (std::size_t t = 0; t < test_steps_; ++t) {
    for (std::size_t k = 0; k < nn::kOutputs; ++k) put(layout_.test_outputs, t * nn::kOutputs + k, expected[t][k]);
  }
  seal();
  LoadedModel check(bytes_);
  if (!check.self_test().passed) throw std::logic_error("the exported blob fails its own self-test");
  return bytes_;
}

}  // namespace turner::nn_host

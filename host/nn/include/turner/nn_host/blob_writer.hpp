// Writes model blobs (model_blob_layout.hpp): the header and normalisation, then the caller
// fills the weights, then finish() runs the test inputs through the blob with the same
// inference code a device runs, stores those outputs as the expected self-test outputs,
// and seals everything with the CRC-32.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "turner/nn/model_blob_layout.hpp"
#include "turner/nn_host/min_max.hpp"

namespace turner::nn_host {

struct BlobProvenance {
  std::uint64_t dataset_hash = 0;
  std::uint64_t seed = 0;
  std::uint32_t epochs = 0;
  float validation_loss = 0.0f;
  std::string source;  // cut to 32 characters
};

struct BlobHeader {
  nn::blob::Scheme scheme = nn::blob::Scheme::float32;
  nn::ModelDims dims;
  std::uint32_t input_headroom_log2 = 0;
  float test_tolerance = 0.0f;
  BlobProvenance provenance;
};

class BlobWriter {
 public:
  // Throws std::invalid_argument when the dimensions are beyond the format's capacity.
  BlobWriter(const BlobHeader& header, const MinMax& normalisation,
             const std::vector<std::array<float, nn::kInputs>>& test_inputs);

  [[nodiscard]] const nn::blob::Layout& layout() const { return layout_; }

  template <typename T>
  void put(std::size_t offset, std::size_t index, T value) {
    std::memcpy(bytes_.data() + offset + index * sizeof(T), &value, sizeof(T));
  }

  // Throws std::logic_error if the blob it wrote is refused or fails its own self-test.
  std::vector<std::uint8_t> finish();

 private:
  void seal();

  nn::blob::Layout layout_;
  std::uint32_t test_steps_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace turner::nn_host

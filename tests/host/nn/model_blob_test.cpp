// Model blobs: what the exporter writes parses and runs like the trainer's network, and a
// blob with a wrong field is refused with an error that names the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "random_model.hpp"
#include "turner/codec/crc32.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/nn_host/bptt.hpp"
#include "turner/nn_host/loaded_model.hpp"

namespace {

using namespace turner;
using namespace turner::nn_host;
namespace h = nn::blob::header;

class Blob : public ::testing::Test {
 protected:
  const Parameters<float> p = test_models::parameters(2, 8, 3);
  const std::vector<Sequence> walks = test_models::random_walks(3, 40, 1);
  const std::vector<std::uint8_t> float_bytes = test_models::float_blob(p, walks);
  const std::vector<std::uint8_t> int8_bytes = test_models::int8_blob(p, walks);
};

TEST_F(Blob, FloatBlobRunsLikeTheTrainersNetwork) {
  LoadedModel model(float_bytes);
  EXPECT_TRUE(model.self_test().passed);
  const auto data = normalise(walks, test_models::ranges());
  Bptt<float> bptt;
  const Batch<float> batch = make_batch<float>({&data[0]});
  bptt.forward(p, batch, 0.0f);
  model.reset();
  float worst = 0.0f;
  for (std::size_t k = 0; k < walks[0].steps(); ++k) {
    model.step(walks[0].input(k));
    for (std::size_t o = 0; o < nn::kOutputs; ++o) {
      worst = std::max(worst,
                       std::abs(model.output_normalised()[o] - bptt.predictions()(Eigen::Index(o), Eigen::Index(k))));
    }
  }
  EXPECT_LT(worst, 2e-5f);
}

TEST_F(Blob, FloatBlobRoundTripsToTheSameParameters) {
  LoadedModel model(float_bytes);
  const Parameters<float> back = import_float_parameters(model.view());
  EXPECT_TRUE(std::equal(p.flat().begin(), p.flat().end(), back.flat().begin()));
  EXPECT_EQ(model.view().provenance.dataset_hash, 0x1234u);
  EXPECT_EQ(model.view().provenance.epochs, 42u);
  EXPECT_STREQ(model.view().provenance.source.data(), "test");
}

TEST_F(Blob, Int8BlobPassesItsSelfTestBitExactly) {
  LoadedModel model(int8_bytes);
  const nn::SelfTestResult r = model.self_test();
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.max_error, 0.0f);
  EXPECT_EQ(model.view().test.tolerance, 0.0f);
  EXPECT_EQ(model.view().scheme, nn::blob::Scheme::int8_rows);
}

// Changes a field, reseals the CRC (unless the CRC is what is tested) and parses.
nn::blob::Error refusal(std::vector<std::uint8_t> bytes, const std::function<void(std::vector<std::uint8_t>&)>& change,
                        bool reseal = true) {
  change(bytes);
  if (reseal) {
    const std::uint32_t crc = codec::crc32(std::span<const std::uint8_t>(bytes.data(), bytes.size() - 4));
    std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  }
  const auto parsed = nn::parse_model_blob(bytes);
  EXPECT_FALSE(parsed.has_value()) << "the changed blob was accepted";
  return parsed ? nn::blob::Error{} : parsed.error();
}

template <typename T>
std::function<void(std::vector<std::uint8_t>&)> set(std::size_t offset, T value) {
  return [=](std::vector<std::uint8_t>& b) { std::memcpy(b.data() + offset, &value, sizeof(T)); };
}

std::string text(const nn::blob::Error& e) {
  char buffer[300];
  nn::blob::describe(e, buffer);
  return buffer;
}

void expect_field(const nn::blob::Error& e, nn::blob::Field field, const std::string& words) {
  EXPECT_EQ(e.field, field) << text(e);
  EXPECT_NE(text(e).find(nn::blob::field_name(field)), std::string::npos) << text(e);
  EXPECT_NE(text(e).find(words), std::string::npos) << text(e);
}

TEST_F(Blob, WrongMagicIsRefused) {
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kMagic, 0x46464952u)), nn::blob::Field::magic,
               "is 0x46464952, expected 0x4d4e5254");
}

TEST_F(Blob, OtherVersionIsRefused) {
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kVersion, 2)), nn::blob::Field::version,
               "is 2, which this build does not read (it reads 1)");
}

TEST_F(Blob, DamagedByteFailsTheCrc) {
  const auto flip = [](std::vector<std::uint8_t>& b) { b[b.size() / 2] ^= 0x10; };
  expect_field(refusal(float_bytes, flip, false), nn::blob::Field::crc, "copy it again");
}

TEST_F(Blob, TruncatedOrExtendedBlobIsRefused) {
  const auto cut = [](std::vector<std::uint8_t>& b) { b.resize(b.size() - 8); };
  const std::string whole = std::to_string(float_bytes.size()), held = std::to_string(float_bytes.size() - 8);
  expect_field(refusal(float_bytes, cut, false), nn::blob::Field::total_bytes,
               "the header declares a total size of " + whole + " bytes but the file holds " + held +
                   " (truncated: copy it again or export it again)");
  const auto extended = [](std::vector<std::uint8_t>& b) { b.resize(b.size() + 4); };
  expect_field(refusal(float_bytes, extended, false), nn::blob::Field::total_bytes,
               "but the file holds " + std::to_string(float_bytes.size() + 4) + " (4 bytes more than the blob");
  const auto odd = [](std::vector<std::uint8_t>& b) {
    b.push_back(0);
    const auto n = static_cast<std::uint32_t>(b.size());
    std::memcpy(b.data() + h::kTotalBytes, &n, sizeof n);
  };
  expect_field(refusal(float_bytes, odd, false), nn::blob::Field::total_bytes, "not a multiple of 4");
  const auto header_only = [](std::vector<std::uint8_t>& b) { b.resize(50); };
  expect_field(refusal(float_bytes, header_only, false), nn::blob::Field::header, "needs 104 bytes, the blob has 50");
}

TEST_F(Blob, DimensionsBeyondCapacityAreRefused) {
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kLayers, 9)), nn::blob::Field::layers, "is 9, outside 1..8");
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kUnits, 300)), nn::blob::Field::units,
               "is 300, outside 4..256");
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kUnits, 10)), nn::blob::Field::units, "not a multiple of 4");
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kInputs, 20)), nn::blob::Field::inputs, "is 20, expected 24");
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kUnits, 12)), nn::blob::Field::total_bytes, "expected");
}

TEST_F(Blob, UnknownSchemeIsRefused) {
  expect_field(refusal(float_bytes, set<std::uint32_t>(h::kScheme, 7)), nn::blob::Field::scheme, "is 7");
}

TEST_F(Blob, NonFiniteValuesAreRefusedWhereTheyAre) {
  const nn::blob::Layout at = nn::blob::layout({2, 8}, nn::blob::Scheme::float32, 4);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  auto e = refusal(float_bytes, set<float>(at.layers[1].weights + 4 * 17, nan));
  expect_field(e, nn::blob::Field::gate_weights, "of layer 2 at element 17 is not a finite number");
  expect_field(refusal(float_bytes, set<float>(at.input_max + 4 * 3, inf)), nn::blob::Field::normalisation,
               "not a finite number");
  expect_field(refusal(float_bytes, set<float>(at.output_bias, nan)), nn::blob::Field::output_bias, "not a finite");
  expect_field(refusal(float_bytes, set<float>(at.test_outputs + 8, nan)), nn::blob::Field::test_outputs,
               "not a finite");
  expect_field(refusal(float_bytes, set<float>(at.input_min + 4 * 5, 100.0f)), nn::blob::Field::normalisation,
               "minimum not below its maximum");
}

TEST_F(Blob, BadFixedPointFormatsAreRefused) {
  const nn::blob::Layout at = nn::blob::layout({2, 8}, nn::blob::Scheme::int8_rows, 4);
  expect_field(refusal(int8_bytes, set<std::uint32_t>(at.layers[0].cell_frac_bits, 20)),
               nn::blob::Field::cell_frac_bits, "of layer 1 is 20, outside 8..15");
  expect_field(refusal(int8_bytes, set<std::uint8_t>(at.layers[1].shift_h + 5, 12)), nn::blob::Field::row_shift,
               "is 12, outside 33..62");
  expect_field(refusal(int8_bytes, set<std::int8_t>(at.layers[1].weights + 9, -128)), nn::blob::Field::gate_weights,
               "is -128, outside -127..127");
  expect_field(refusal(int8_bytes, set<std::uint32_t>(h::kInputHeadroomLog2, 9)), nn::blob::Field::input_headroom,
               "is 9");
}

TEST_F(Blob, MisalignedBlobIsRefused) {
  std::vector<std::uint8_t> shifted(float_bytes.size() + 1);
  std::memcpy(shifted.data() + 1, float_bytes.data(), float_bytes.size());
  const auto parsed = nn::parse_model_blob(std::span<const std::uint8_t>(shifted).subspan(1));
  ASSERT_FALSE(parsed);
  expect_field(parsed.error(), nn::blob::Field::alignment, "4-byte aligned");
}

TEST_F(Blob, EnginesRefuseTheOtherScheme) {
  const auto view = nn::parse_model_blob(float_bytes);
  ASSERT_TRUE(view);
  nn::FixedLstm<2, 8> fixed;
  EXPECT_EQ(fixed.bind(*view), nn::BindError::wrong_scheme);
  nn::FloatLstm<1, 8> too_small;
  EXPECT_EQ(too_small.bind(*view), nn::BindError::beyond_capacity);
  nn::FloatLstm<2, 8> fits;
  EXPECT_FALSE(fits.bind(*view).has_value());
}

}  // namespace

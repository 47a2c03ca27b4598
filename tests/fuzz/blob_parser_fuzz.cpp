// libFuzzer target: the model blob parser, and the self-test of a float blob it accepts (the
// fixed-point engine is not built with clang: tests/fuzz/CMakeLists.txt says why; int8 blobs
// are parsed, every table and scale checked, but not run). The fuzzer cannot compute CRC-32s, so when the input's first
// byte is odd the target seals the rest itself (its total size and CRC made right) and the parser's later checks, and
// the engine, get explored too; otherwise the input is parsed as it is.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "turner/codec/crc32.hpp"
#include "turner/nn/float_lstm.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/nn/model_blob_layout.hpp"
#include "turner/nn/self_test.hpp"

namespace {

using namespace turner::nn;

// A small capacity: blobs beyond it are refused by bind(), and a run stays fast.
FloatLstm<2, 64> g_float;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool seal = (data[0] & 1) != 0;
  // A 4-byte aligned copy, as a blob lies in a flash slot.
  std::vector<std::uint32_t> words((size - 1 + 3) / 4);
  if (size > 1) std::memcpy(words.data(), data + 1, size - 1);
  const std::span<std::uint8_t> blob(reinterpret_cast<std::uint8_t*>(words.data()), size - 1);
  if (seal && blob.size() >= blob::header::kSize + 4) {
    const auto total = static_cast<std::uint32_t>(blob.size());
    std::memcpy(blob.data() + blob::header::kTotalBytes, &total, 4);
    const std::uint32_t crc = turner::codec::crc32(blob.first(blob.size() - 4));
    std::memcpy(blob.data() + blob.size() - 4, &crc, 4);
  }
  const auto parsed = parse_model_blob(blob);
  if (!parsed) {
    char text[256];
    blob::describe(parsed.error(), text);
    return 0;
  }
  if (parsed->scheme == blob::Scheme::float32 && !g_float.bind(*parsed)) (void)run_self_test(g_float, *parsed);
  return 0;
}

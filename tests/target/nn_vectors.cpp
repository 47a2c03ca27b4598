// The S2SM inference paths' cross-target check: the same models (generated from seeds) and
// the same input sequences through the same code on the host and on each Cortex-M under
// QEMU, printing digests (CRC-32 over the bit patterns of every output) and sample values.
// tools/qemu-run --expect-from compares both outputs byte for byte: the fixed-point path,
// its tables, kernels and slicing, and the float path must give the same bits everywhere.
#include <array>
#include <cstdint>

#include "random_model_blob.hpp"
#include "turner/codec/crc32.hpp"
#include "turner/hal/console.hpp"
#include "turner/math/scalar.hpp"
#include "turner/nn/activation_tables.hpp"
#include "turner/nn/fixed_lstm.hpp"
#include "turner/nn/float_lstm.hpp"
#include "turner/nn/int8_rows.hpp"
#include "turner/nn/sliced_step.hpp"
#include "turner/text/text_buffer.hpp"
#include "xorshift.hpp"

namespace {

using namespace turner;

constexpr nn::ModelDims kLargest{8, 200};
alignas(8) std::uint8_t g_blob[testing::model_blob_bytes(kLargest, nn::blob::Scheme::int8_rows)];
nn::FixedLstm<8, 200> g_fixed;
nn::FixedLstm<8, 200> g_sliced;
nn::FloatLstm<2, 16> g_float;
text::TextBuffer<256> line;

void emit() {
  line.append_char('\n');
  hal::console_write(line.view());
  line.clear();
}

void value(const char* name, float v) {
  line.append(" ")
      .append(name)
      .append("=")
      .append_fixed(v, 6)
      .append("(")
      .append_hex32(__builtin_bit_cast(std::uint32_t, v))
      .append(")");
}

void add(codec::Crc32& crc, std::span<const float> values) {
  for (const float v : values) crc.update_u32(__builtin_bit_cast(std::uint32_t, v));
}

void tables() {
  codec::Crc32 sigmoid, tanh;
  for (std::int32_t code = -32768; code <= 32767; ++code) {
    sigmoid.update_u32(static_cast<std::uint16_t>(nn::fixed::sigmoid_q15(static_cast<std::int16_t>(code))));
    tanh.update_u32(static_cast<std::uint16_t>(nn::fixed::tanh_q15(static_cast<std::int16_t>(code))));
  }
  line.append("tables sigmoid crc=").append_hex32(sigmoid.value()).append(" tanh crc=").append_hex32(tanh.value());
  line.append(" sigmoid(1.0)=")
      .append_int(nn::fixed::sigmoid_q15(4096))
      .append(" tanh(-0.5)=")
      .append_int(nn::fixed::tanh_q15(-2048));
  emit();
}

// A smooth random walk of inputs in the normalised range, a little beyond it now and then.
class InputWalk {
 public:
  explicit InputWalk(std::uint32_t seed) : rng_(seed) {}
  std::span<const float, nn::kInputs> next() {
    for (float& v : x_) v = math::clamp(v + rng_.uniform(-0.08f, 0.08f), -1.3f, 1.3f);
    return x_;
  }

 private:
  testing::Xorshift32 rng_;
  std::array<float, nn::kInputs> x_{};
};

template <typename Engine>
void run_model(const char* name, Engine& engine, const nn::ModelDims& d, nn::blob::Scheme scheme, std::uint32_t seed,
               int steps) {
  const auto bytes = testing::make_random_model_blob(g_blob, d, scheme, seed);
  const auto view = nn::parse_model_blob(bytes);
  if (!view) {
    line.append(name).append(": blob refused");
    emit();
    return;
  }
  if (engine.bind(*view)) {
    line.append(name).append(": engine refused the model");
    emit();
    return;
  }
  InputWalk walk(seed ^ 0xABCDu);
  codec::Crc32 crc;
  for (int k = 1; k <= steps; ++k) {
    const auto out = nn::run_step(engine, walk.next());
    add(crc, out);
    if (k % (steps / 2) == 0) {
      line.append(name).append(" step=").append_int(k).append(" crc=").append_hex32(crc.value());
      value("y0", out[0]);
      value("y41", out[41]);
      emit();
    }
  }
}

// The same model stepped whole and in slices of a ten-tick budget must agree bit for bit.
void sliced(const nn::ModelDims& d, std::uint32_t seed, int steps) {
  const auto bytes = testing::make_random_model_blob(g_blob, d, nn::blob::Scheme::int8_rows, seed);
  const auto view = nn::parse_model_blob(bytes);
  if (!view || g_fixed.bind(*view) || g_sliced.bind(*view)) return;
  nn::SlicedStep<nn::FixedLstmCore> step(g_sliced);
  const std::uint32_t budget = nn::budget_for_ticks(d, 10);
  InputWalk walk(seed);
  int mismatches = 0;
  std::uint32_t most_ticks = 0;
  for (int k = 0; k < steps; ++k) {
    const auto input = walk.next();
    const auto whole = nn::run_step(g_fixed, input);
    step.start(input);
    std::uint32_t ticks = 0;
    while (!step.done()) {
      step.run(budget);
      ++ticks;
    }
    most_ticks = ticks > most_ticks ? ticks : most_ticks;
    for (std::size_t i = 0; i < nn::kOutputs; ++i) mismatches += whole[i] != g_sliced.output()[i] ? 1 : 0;
  }
  line.append("sliced ").append_uint(d.layers).append("x").append_uint(d.units).append(": budget ").append_uint(budget);
  line.append(" MACs/tick, at most ").append_uint(most_ticks).append(" ticks a step, ").append_int(mismatches);
  line.append(" outputs differ from whole steps");
  emit();
}

void refusal() {
  const auto bytes = testing::make_random_model_blob(g_blob, {2, 16}, nn::blob::Scheme::int8_rows, 5);
  g_blob[bytes.size() / 2] ^= 0x01u;
  const auto view = nn::parse_model_blob(bytes);
  char text[200];
  if (!view) nn::blob::describe(view.error(), text);
  line.append("damaged blob: ").append(view ? "accepted" : text);
  emit();
}

}  // namespace

int main() {
  tables();
  run_model("fixed 2x64", g_fixed, {2, 64}, nn::blob::Scheme::int8_rows, 11, 400);
  run_model("fixed 4x128", g_fixed, {4, 128}, nn::blob::Scheme::int8_rows, 12, 100);
  run_model("fixed 8x200", g_fixed, {8, 200}, nn::blob::Scheme::int8_rows, 13, 20);
  run_model("float 2x16", g_float, {2, 16}, nn::blob::Scheme::float32, 14, 200);
  sliced({3, 64}, 15, 50);
  refusal();
  line.append("nn vectors done");
  emit();
  return 0;
}

// Executed instructions of one S2SM model step on the Cortex-M under QEMU (-icount: one
// SysTick count per 40 instructions, exactly repeatable), fixed point for 2 × 64 (the
// CMSIS-NN anchor's size), the embedded default and the paper's 8 × 200, float for 2 × 64;
// then the slice scheduler over ten 2 ms ticks (one 20 ms inference period), the worst
// tick against the inference share a tick can give, and the flash and RAM each size needs.
#include <cstdint>

#include "../../tests/target/random_model_blob.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/cortex_m/stack_watermark.hpp"
#include "turner/hal/cortex_m/systick.hpp"
#include "turner/nn/embedded_default.hpp"
#include "turner/nn/fixed_lstm.hpp"
#include "turner/nn/float_lstm.hpp"
#include "turner/nn/sliced_step.hpp"
#include "turner/text/text_buffer.hpp"

namespace {

using namespace turner;
namespace systick = hal::cortex_m::systick;

constexpr int kSteps = 10;
constexpr std::uint32_t kTicksPerInference = 10;  // 20 ms inference, 2 ms control (Sec. IV-C)

alignas(8) std::uint8_t g_blob[testing::model_blob_bytes({8, 200}, nn::blob::Scheme::int8_rows)];
nn::FixedLstm<8, 200> g_fixed;
nn::FloatLstm<2, 64> g_float;
std::array<std::array<float, nn::kInputs>, kSteps> g_inputs;
text::TextBuffer<256> line;

void emit() {
  line.append_char('\n');
  hal::console_write(line.view());
  line.clear();
}

std::uint64_t instructions(std::uint64_t counts) { return counts * systick::kInstructionsPerCountUnderIcount0; }

template <typename Engine>
std::uint64_t mean_step(Engine& engine) {
  engine.reset();
  const std::uint32_t begin = systick::now();
  for (const auto& x : g_inputs) nn::run_step(engine, x);
  return instructions(systick::elapsed(begin, systick::now())) / kSteps;
}

template <typename Engine>
bool bind(Engine& engine, const nn::ModelDims& d, nn::blob::Scheme scheme) {
  const auto view = nn::parse_model_blob(testing::make_random_model_blob(g_blob, d, scheme, d.units));
  return view && !engine.bind(*view);
}

void fixed_size(const char* role, const nn::ModelDims& d) {
  if (!bind(g_fixed, d, nn::blob::Scheme::int8_rows)) return;
  const std::uint64_t step = mean_step(g_fixed);
  const std::size_t flash = testing::model_blob_bytes(d, nn::blob::Scheme::int8_rows);
  const std::size_t ram = nn::lstm_state_values(d.layers, d.units) * sizeof(std::int16_t);
  line.append("fixed ").append_uint(d.layers).append("x").append_uint(d.units).append(" (").append(role).append("): ");
  line.append_uint(step).append(" instructions/step, ").append_uint(d.step_macs()).append(" MACs (");
  line.append_fixed(static_cast<float>(step) / static_cast<float>(d.step_macs()), 2).append("/MAC); blob ");
  line.append_uint(flash).append(" B flash, state ").append_uint(ram).append(" B RAM");
  emit();

  // Sliced: every tick's share, over several steps.
  nn::SlicedStep<nn::FixedLstmCore> sliced(g_fixed);
  const std::uint32_t budget = nn::budget_for_ticks(d, kTicksPerInference);
  std::uint32_t worst = 0, most_ticks = 0;
  for (const auto& x : g_inputs) {
    sliced.start(x);
    std::uint32_t ticks = 0;
    while (!sliced.done()) {
      const std::uint32_t t0 = systick::now();
      sliced.run(budget);
      const std::uint32_t used = systick::elapsed(t0, systick::now());
      worst = used > worst ? used : worst;
      ++ticks;
    }
    most_ticks = ticks > most_ticks ? ticks : most_ticks;
  }
  const std::uint64_t worst_instructions = instructions(worst + 1);  // + the 40-instruction resolution
  line.append("  sliced over ").append_uint(kTicksPerInference).append(" ticks: budget ").append_uint(budget);
  line.append(" MACs/tick, ")
      .append_uint(most_ticks)
      .append(" ticks/step, worst tick ")
      .append_uint(worst_instructions);
  line.append(" instructions; share limit ").append_uint(nn::kInferenceInstructionsPerTick).append(": ");
  line.append(worst_instructions <= nn::kInferenceInstructionsPerTick ? "within" : "EXCEEDED");
  emit();
}

}  // namespace

int main() {
  testing::Xorshift32 rng(0x5EEDu);
  for (auto& x : g_inputs) {
    for (float& v : x) v = rng.uniform(-1.0f, 1.0f);
  }
  systick::start_free_running();
  fixed_size("the CMSIS-NN anchor's size", {2, 64});
  fixed_size("embedded default", nn::kEmbeddedDefault);
  fixed_size("candidate", {3, 96});
  fixed_size("candidate", {4, 128});
  fixed_size("the paper's size", {8, 200});
  if (bind(g_float, {2, 64}, nn::blob::Scheme::float32)) {
    line.append("float 2x64: ").append_uint(mean_step(g_float)).append(" instructions/step, blob ");
    line.append_uint(testing::model_blob_bytes({2, 64}, nn::blob::Scheme::float32)).append(" B");
    emit();
  }
  systick::stop();
  line.append("stack used ").append_uint(hal::cortex_m::stack_used_bytes()).append(" B");
  emit();
  return 0;
}

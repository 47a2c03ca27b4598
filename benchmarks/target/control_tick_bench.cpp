// Executed instructions of one 2 ms control tick (both arms, 8 joints each: pseudo-
// differentiators, DOBs, RFOBs, eqs. 3–4, limits) on the Cortex-M under QEMU. Run with
// tools/qemu-run --icount, where SysTick advances once per 40 instructions, exactly.
#include <cstdint>

#include "../../tests/target/xorshift.hpp"
#include "turner/control/bilateral_controller.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/cortex_m/stack_watermark.hpp"
#include "turner/hal/cortex_m/systick.hpp"
#include "turner/text/text_buffer.hpp"

namespace {

using namespace turner;
namespace systick = hal::cortex_m::systick;

constexpr int kTicks = 2000;

// Inputs are prepared beforehand so that only the tick is measured.
PerJoint<float> g_leader[kTicks];
PerJoint<float> g_follower[kTicks];
control::BilateralController g_controller;

std::uint64_t instructions(std::uint64_t counts) { return counts * systick::kInstructionsPerCountUnderIcount0; }

}  // namespace

int main() {
  testing::Xorshift32 rng(0xBE7C4u);
  PerJoint<float> l{}, f{};
  for (int k = 0; k < kTicks; ++k) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      l[i] += rng.uniform(-0.002f, 0.002f);
      f[i] += rng.uniform(-0.002f, 0.002f);
    }
    g_leader[k] = l;
    g_follower[k] = f;
  }
  if (g_controller.configure(control::paper_config())) return 1;
  g_controller.reset(g_leader[0], g_follower[0]);

  // All ticks in one interval: the mean, free of the 40-instruction granularity.
  systick::start_free_running();
  const std::uint32_t begin = systick::now();
  for (int k = 0; k < kTicks; ++k) g_controller.tick(g_leader[k], g_follower[k]);
  const std::uint32_t total = systick::elapsed(begin, systick::now());

  // Then tick by tick, for the spread.
  g_controller.reset(g_leader[0], g_follower[0]);
  std::uint32_t worst = 0;
  std::uint32_t best = 0xFFFFFFFFu;
  for (int k = 0; k < kTicks; ++k) {
    const std::uint32_t t0 = systick::now();
    g_controller.tick(g_leader[k], g_follower[k]);
    const std::uint32_t used = systick::elapsed(t0, systick::now());
    worst = used > worst ? used : worst;
    best = used < best ? used : best;
  }
  systick::stop();

  text::TextBuffer<256> line;
  line.append("control tick, 2 arms x 8 joints: ").append_uint(instructions(total) / kTicks);
  line.append(" instructions mean over ").append_int(kTicks).append(" ticks (");
  line.append_uint(instructions(best)).append("..").append_uint(instructions(worst));
  line.append(" per tick, 40-instruction resolution); stack used ").append_uint(hal::cortex_m::stack_used_bytes());
  line.append(" B\n");
  hal::console_write(line.view());
  return 0;
}

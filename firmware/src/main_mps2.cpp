// The firmware image for QEMU's MPS2 boards, which have no robot attached: the teleoperation
// loop runs every 2 ms from the SysTick interrupt against modelled arms (hal/model), for two
// seconds, then reports the tick cost and exits. With nobody on the leader both arms must
// stay where they started, their gravity load carried by the disturbance observers.
#include <cstdint>

#include "turner/firmware/teleop_loop.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/cortex_m/stack_watermark.hpp"
#include "turner/hal/cortex_m/systick.hpp"
#include "turner/hal/model/model_joint_bus.hpp"
#include "turner/math/scalar.hpp"
#include "turner/robot/crane_x7.hpp"
#include "turner/text/text_buffer.hpp"

namespace {

using namespace turner;
namespace systick = hal::cortex_m::systick;

constexpr std::uint32_t kPeriodCounts = static_cast<std::uint32_t>(systick::kClock_Hz * crane_x7::kControlPeriod_s);
constexpr int kTicks = 1000;

volatile std::uint32_t g_periods = 0;
control::BilateralController g_controller;

}  // namespace

extern "C" void SysTick_Handler() { g_periods = g_periods + 1; }

int main() {
  const PerJoint<float> start = {0.0f, 0.3f, 0.0f, -1.2f, 0.0f, 0.4f, 0.0f, 0.3f};
  if (g_controller.configure(control::paper_config())) return 1;
  hal::model::ModelJointBus bus(g_controller.config().leader, g_controller.config().follower, start,
                                crane_x7::kControlPeriod_s);
  firmware::TeleopLoop loop(bus, g_controller);
  if (!loop.start()) return 1;

  systick::start_periodic(kPeriodCounts);
  std::uint32_t worst_counts = 0;
  std::uint32_t overruns = 0;
  int faults = 0;
  std::uint32_t seen = g_periods;
  for (int k = 0; k < kTicks; ++k) {
    while (g_periods == seen) asm volatile("wfi");
    seen = g_periods;
    if (loop.tick() != firmware::TickStatus::ok) ++faults;
    const std::uint32_t used = kPeriodCounts - 1 - systick::now();
    if (g_periods != seen) ++overruns;  // the next period began before this tick finished
    if (used > worst_counts) worst_counts = used;
  }
  systick::stop();

  float drift = 0.0f;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const float d = math::abs(bus.plant(hal::Arm::follower).theta()[i] - start[i]);
    if (d > drift) drift = d;
  }
  text::TextBuffer<256> line;
  line.append("turner firmware: ").append_int(kTicks).append(" teleop ticks, ").append_uint(overruns);
  line.append(" overruns, ").append_int(faults).append(" faults, worst tick ");
  line.append_uint(static_cast<std::uint64_t>(worst_counts) * systick::kInstructionsPerCountUnderIcount0);
  line.append(" instructions (under -icount), follower drift ").append_fixed(drift, 5).append(" rad, stack used ");
  line.append_uint(hal::cortex_m::stack_used_bytes()).append(" of ").append_uint(hal::cortex_m::stack_size_bytes());
  line.append(" B\n");
  hal::console_write(line.view());
  return overruns == 0 && faults == 0 && drift < 0.01f ? 0 : 1;
}

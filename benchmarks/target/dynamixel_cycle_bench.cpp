// Executed instructions of one arm's Dynamixel bus cycle in the firmware (Sync Read encoded,
// eight status packets decoded and checked, the angles converted, Sync Write encoded) on the
// Cortex-M under QEMU: what the bus costs the CPU per 2 ms
// period, to add to the control tick; the servos answering are not counted, the in-memory
// queues standing in for the UART are. Run with tools/qemu-run --icount.
#include <cstdint>

#include "../../tests/target/servo_bench_rig.hpp"
#include "../../tests/target/xorshift.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/cortex_m/systick.hpp"
#include "turner/text/text_buffer.hpp"

namespace {

using namespace turner;
namespace systick = hal::cortex_m::systick;

constexpr int kPeriods = 1000;

std::uint64_t instructions(std::uint64_t counts) { return counts * systick::kInstructionsPerCountUnderIcount0; }

}  // namespace

int main() {
  static testing::ServoBenchRig rig(hal::dynamixel::crane_x7_servos());
  if (!rig.set_up()) return 1;
  testing::Xorshift32 rng(0xBE7C5u);
  PerJoint<float> theta{}, command{};
  std::uint64_t driver = 0;
  systick::start_free_running();
  for (int k = 0; k < kPeriods; ++k) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      theta[i] = rng.uniform(-2.0f, 2.0f);
      command[i] = rng.uniform(-3.0f, 3.0f);
    }
    rig.servos.set_present(theta, theta, command);
    // The request, then the servos answer (not counted), then the replies and the write.
    std::uint32_t t0 = systick::now();
    rig.arm.request(0);
    driver += systick::elapsed(t0, systick::now());
    rig.exchange();
    t0 = systick::now();
    rig.arm.poll(0);
    PerJoint<float> angles{};
    const bool read = rig.arm.read_angles(angles);
    rig.arm.write_torques(command);
    driver += systick::elapsed(t0, systick::now());
    rig.exchange();
    if (!read) return 2;
  }
  systick::stop();
  text::TextBuffer<256> line;
  line.append("dynamixel bus cycle, one arm (8 servos): ").append_uint(instructions(driver) / kPeriods);
  line.append(" instructions mean over ").append_int(kPeriods).append(" periods (an in-memory queue for the UART)\n");
  hal::console_write(line.view());
  return 0;
}

// The Dynamixel driver's cross-target check: packets, the servos' setup, 500 periods of
// random angles, velocities and torques through the driver and the emulated servos, and the
// faults, printed as digests; tools/qemu-run --expect-from compares host and Cortex-M output
// byte for byte.
#include <cstdint>

#include "servo_bench_rig.hpp"
#include "turner/codec/crc32.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/dynamixel/crc16.hpp"
#include "turner/text/text_buffer.hpp"
#include "xorshift.hpp"

namespace {

using namespace turner;
namespace dx = hal::dynamixel;

text::TextBuffer<256> line;

void emit() {
  line.append_char('\n');
  hal::console_write(line.view());
  line.clear();
}

void add(codec::Crc32& crc, float v) { crc.update_u32(__builtin_bit_cast(std::uint32_t, v)); }

void packets() {
  const std::uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  codec::Crc32 crc;
  std::uint8_t out[dx::packet_capacity(64)];
  testing::Xorshift32 rng(0xD1A0001u);
  std::uint8_t params[64];
  for (int k = 0; k < 200; ++k) {
    const std::size_t n = rng.next() % 64;
    // Often 0xFF and 0xFD, so that stuffing is exercised.
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t r = rng.next() % 4;
      params[i] = r == 0 ? 0xFF : r == 1 ? 0xFD : static_cast<std::uint8_t>(rng.next());
    }
    const std::size_t size = dx::encode(static_cast<std::uint8_t>(k % 253), dx::Instruction::write, {params, n}, out);
    crc.update({out, size});
    std::uint8_t buffer[128];
    dx::PacketDecoder d(buffer);
    for (std::size_t i = 0; i < size; ++i) {
      const dx::PacketDecoder::Result r = d.push(out[i]);
      if (r.complete) crc.update(r.packet.params);
    }
  }
  line.append("packets crc16(123456789)=")
      .append_hex32(dx::crc16(check))
      .append(" encode+decode crc=")
      .append_hex32(crc.value());
  emit();
}

void periods() {
  static testing::ServoBenchRig rig(dx::crane_x7_servos());
  line.append("setup ").append(rig.set_up() ? "done" : "failed");
  emit();
  testing::Xorshift32 rng(0xD1A0002u);
  codec::Crc32 angles, torques;
  for (int k = 0; k < 500; ++k) {
    PerJoint<float> theta{}, omega{}, tau{}, command{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      theta[i] = rng.uniform(-2.5f, 2.5f);
      omega[i] = rng.uniform(-3.0f, 3.0f);
      tau[i] = rng.uniform(-4.0f, 4.0f);
      command[i] = rng.uniform(-12.0f, 12.0f);
    }
    rig.servos.set_present(theta, omega, tau);
    rig.arm.request(static_cast<std::uint32_t>(k) * 2000u);
    rig.exchange();
    rig.arm.poll(static_cast<std::uint32_t>(k) * 2000u + 500u);
    PerJoint<float> read{};
    if (!rig.arm.read_angles(read)) {
      line.append("period ").append_int(k).append(" incomplete");
      emit();
      return;
    }
    for (std::size_t i = 0; i < kJointCount; ++i) {
      add(angles, read[i]);
      add(angles, rig.arm.velocity(i));
      add(angles, rig.arm.torque(i));
    }
    rig.arm.write_torques(command);
    rig.exchange();
    for (const float t : rig.servos.goal_torque()) add(torques, t);
  }
  line.append("periods 500 angles crc=")
      .append_hex32(angles.value())
      .append(" goal torques crc=")
      .append_hex32(torques.value());
  line.append(" cycle us=").append_uint(rig.arm.timing().last_cycle_us);
  emit();
  rig.servos.set_silent(joint(6), true);
  rig.arm.request(0);
  rig.exchange();
  rig.arm.poll(0);
  PerJoint<float> read{};
  line.append("silent: read ").append(rig.arm.read_angles(read) ? "yes" : "no").append(" fault ");
  line.append_uint(static_cast<std::uint32_t>(rig.arm.fault().kind))
      .append(" id ")
      .append_uint(rig.arm.fault().servo_id);
  emit();
  rig.servos.set_silent(joint(6), false);
  rig.servos.raise_hardware_error(joint(1), 0x10);
  for (int k = 0; k < 2; ++k) {
    rig.arm.request(0);
    rig.exchange();
    rig.arm.poll(0);
    (void)rig.arm.read_angles(read);
  }
  line.append("hardware error: fault ").append_uint(static_cast<std::uint32_t>(rig.arm.fault().kind));
  line.append(" id ").append_uint(rig.arm.fault().servo_id).append(" bits ").append_uint(rig.arm.fault().code);
  emit();
}

}  // namespace

int main() {
  packets();
  periods();
  return 0;
}

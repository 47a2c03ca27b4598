// The controller's cross-target check: the same input vectors through the same code on the
// host and on each Cortex-M under QEMU, printing digests (CRC-32 over the bit patterns of
// every output float) and sample values. tools/qemu-run --expect-from compares the two
// outputs byte for byte, so any difference in arithmetic between targets fails the test.
#include <cstdint>

#include "turner/codec/crc32.hpp"
#include "turner/control/bilateral_controller.hpp"
#include "turner/hal/console.hpp"
#include "turner/math/scalar.hpp"
#include "turner/plant/teleop_scenario.hpp"
#include "turner/text/text_buffer.hpp"
#include "xorshift.hpp"

namespace {

using namespace turner;

text::TextBuffer<256> line;
control::BilateralController g_controller;

void emit() {
  line.append_char('\n');
  hal::console_write(line.view());
  line.clear();
}

void add(codec::Crc32& crc, float value) { crc.update_u32(__builtin_bit_cast(std::uint32_t, value)); }

void add(codec::Crc32& crc, const PerJoint<float>& values) {
  for (const float v : values) add(crc, v);
}

void add(codec::Crc32& crc, const control::ArmStep& arm) {
  add(crc, arm.response.omega);
  add(crc, arm.response.tau);
  add(crc, arm.tau_dis);
  add(crc, arm.tau_ref);
  add(crc, arm.tau_motor);
  crc.update_u32(static_cast<std::uint32_t>(arm.limits.torque_saturated) |
                 static_cast<std::uint32_t>(arm.limits.over_velocity) << 8 |
                 static_cast<std::uint32_t>(arm.limits.out_of_range) << 16 |
                 static_cast<std::uint32_t>(arm.limits.not_finite) << 24);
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

// sin and exp over their working ranges.
void math_vectors() {
  testing::Xorshift32 rng(0x5EED0001u);
  codec::Crc32 sin_crc, exp_crc;
  for (int i = 0; i < 4000; ++i) {
    add(sin_crc, math::sin(rng.uniform(-20.0f, 20.0f)));
    add(exp_crc, math::exp(rng.uniform(-80.0f, 80.0f)));
  }
  line.append("math sin crc=").append_hex32(sin_crc.value()).append(" exp crc=").append_hex32(exp_crc.value());
  value("sin(1)", math::sin(1.0f));
  value("exp(-0.04)", math::exp(-0.04f));
  emit();
}

// Open loop: smooth random angle sequences into a teleoperation tick, and now and then a
// jump large enough to saturate the torques.
void open_loop_vectors(control::BilateralController& controller) {
  testing::Xorshift32 rng(0x5EED0002u);
  PerJoint<float> leader{}, follower{}, leader_rate{}, follower_rate{};
  controller.reset(leader, follower);
  codec::Crc32 crc;
  for (int k = 1; k <= 3000; ++k) {
    for (std::size_t i = 0; i < kJointCount; ++i) {
      leader_rate[i] = 0.98f * leader_rate[i] + rng.uniform(-0.05f, 0.05f);
      follower_rate[i] = 0.98f * follower_rate[i] + rng.uniform(-0.05f, 0.05f);
      leader[i] += 0.002f * leader_rate[i];
      follower[i] += 0.002f * follower_rate[i];
    }
    if (k % 700 == 0) leader[joint(1)] += 0.5f;
    const control::BilateralStep& s = controller.tick(leader, follower);
    add(crc, s.leader);
    add(crc, s.follower);
    if (k % 500 == 0) {
      line.append("open-loop tick=").append_int(k).append(" crc=").append_hex32(crc.value());
      value("tau_motor_l1", s.leader.tau_motor[0]);
      value("tau_res_f2", s.follower.response.tau[1]);
      emit();
    }
  }
}

// Closed loop: the hand-and-wall teleoperation scenario of the host tests and tool.
void rig_vectors(control::BilateralController& controller) {
  const plant::TeleopScenario scenario;
  plant::BilateralRig rig(controller, plant::TeleopScenario::kStart, scenario.hand(), scenario.wall());
  codec::Crc32 crc;
  for (int k = 0; k < 2500; ++k) {
    const control::BilateralStep& step = rig.step(scenario.hand_target(static_cast<float>(k) * 0.002f));
    add(crc, step.leader);
    add(crc, step.follower);
    add(crc, rig.follower().theta());
    if ((k + 1) % 500 == 0) {
      line.append("rig tick=").append_int(k + 1).append(" crc=").append_hex32(crc.value());
      value("theta_l1", rig.leader().theta()[0]);
      value("hand1", rig.hand_torque()[0]);
      value("wall", rig.wall_torque());
      emit();
    }
  }
}

// Autonomous: eq. (4) alone, the follower tracking a commanded leader response.
void autonomous_vectors(control::BilateralController& controller) {
  plant::DecoupledArmPlant arm(controller.config().follower, PerJoint<float>{});
  controller.reset(PerJoint<float>{}, arm.encoder(4096.0f));
  codec::Crc32 crc;
  control::ArmResponse command{};
  for (int k = 1; k <= 1000; ++k) {
    const float t = static_cast<float>(k) * 0.002f;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      command.theta[i] = 0.3f * math::sin(t * static_cast<float>(i + 1));
      command.tau[i] = 0.05f * math::sin(2.0f * t);
    }
    const control::ArmStep& s = controller.tick_follower(command, arm.encoder(4096.0f));
    arm.advance(s.tau_motor, 0.002f, 20,
                [](const PerJoint<float>&, const PerJoint<float>&) { return PerJoint<float>{}; });
    add(crc, s);
  }
  line.append("autonomous crc=").append_hex32(crc.value());
  value("theta_f7", arm.theta()[6]);
  emit();
}

void config_errors() {
  control::ControllerConfig c = control::paper_config();
  c.follower.inertia[4] = -0.01f;
  static control::BilateralController refused;
  const auto error = refused.configure(c);
  char text[96];
  if (error) control::describe(*error, text);
  line.append("config error: ").append(text);
  emit();
}

}  // namespace

int main() {
  math_vectors();
  if (g_controller.configure(control::paper_config())) return 1;
  open_loop_vectors(g_controller);
  rig_vectors(g_controller);
  autonomous_vectors(g_controller);
  config_errors();
  line.append("controller vectors done");
  emit();
  return 0;
}

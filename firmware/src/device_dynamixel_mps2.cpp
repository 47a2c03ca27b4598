// The device firmware for QEMU's MPS2 boards with real arms: the application with its host
// link on UART0 and the two CRANE-X7 arms' Dynamixel buses on UART1 (leader) and UART2
// (follower); QEMU: -serial pty -serial LEADER_TTY -serial FOLLOWER_TTY, the buses served by
// `turner servo-emulator` or by two adapters' ports. The weight slots are in RAM.
//
// Each 2 ms period: the Sync Reads go out at its start, the replies are taken until both
// buses are whole or kReplyWindow_us has passed, then the tick runs (its Sync Writes end the
// bus cycle). The servos' setup runs once before the loop; a setup that fails is reported
// on the console with the servo and the image stops.
#include "mps2_device.hpp"
#include "turner/control/bilateral_controller.hpp"
#include "turner/firmware/application.hpp"
#include "turner/firmware/serial_transport.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/cortex_m/cmsdk_uart.hpp"
#include "turner/hal/cortex_m/systick_clock.hpp"
#include "turner/hal/dynamixel/dynamixel_joint_bus.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/robot/crane_x7.hpp"
#include "turner/text/text_buffer.hpp"

namespace {

using namespace turner;
using Uart = hal::cortex_m::CmsdkUart;
using Bus = hal::dynamixel::DynamixelJointBus<Uart>;

constexpr std::uint32_t kReplyWindow_us = 1500;
hal::cortex_m::SysTickClock g_clock;

void say(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  hal::console_write({text, n});
}

}  // namespace

extern "C" void SysTick_Handler() { g_clock.on_interrupt(); }

int main() {
  static control::BilateralController controller;
  if (controller.configure(control::paper_config())) return 1;
  static Uart host_uart(hal::cortex_m::kMps2Uart0), leader_uart(hal::cortex_m::kMps2Uart1),
      follower_uart(hal::cortex_m::kMps2Uart2);
  host_uart.start(16);
  leader_uart.start(16);
  follower_uart.start(16);
  static const hal::dynamixel::ArmServoConfig servos = hal::dynamixel::crane_x7_servos();
  static Bus bus(leader_uart, follower_uart, servos, servos);
  g_clock.start();
  for (;;) {
    const hal::dynamixel::SetupState s = bus.setup(g_clock.now_us());
    if (s == hal::dynamixel::SetupState::done) break;
    if (s == hal::dynamixel::SetupState::failed) {
      static char text[200];
      wire::describe(bus.fault(), text);
      say("turner firmware: servo setup failed: ");
      say(text);
      say("\n");
      return 2;
    }
  }
  hal::RamFlash& flash = mps2::erased_slots();
  static firmware::SerialTransport<Uart> transport(host_uart);
  static firmware::DeviceEngine engine;
  static firmware::ModelStore<hal::RamFlash, firmware::DeviceEngine> store(flash, mps2::kSlotBytes, engine,
                                                                           firmware::kEngineCapacity);
  using App = firmware::Application<Bus, firmware::SerialTransport<Uart>, hal::RamFlash, hal::cortex_m::SysTickClock>;
  static App app(bus, transport, store, engine, g_clock, controller, mps2::kKind);
  const auto read_servos = [](std::uint32_t window_us) {
    const std::uint32_t start = g_clock.now_us();
    bus.request(start);
    while (!bus.complete() && g_clock.now_us() - start < window_us) bus.poll(g_clock.now_us());
  };
  // The first angles may take a while: the buses just came up, and a servo answers only once
  // it has booted after power-up. Ask again, in 50 ms windows, for up to 2 s; the loop's own
  // reads then have one period each.
  for (int attempt = 0; attempt < 40; ++attempt) {
    read_servos(50'000);
    if (bus.complete()) break;
  }
  if (!app.start()) {
    say("turner firmware: the servos did not report their angles\n");
    return 3;
  }
  say("turner firmware: device on UART0, Dynamixel buses on UART1 and UART2, 2 ms loop running\n");
  std::uint32_t seen = g_clock.periods();
  for (;;) {
    app.poll();
    bus.poll(g_clock.now_us());
    if (g_clock.periods() != seen) {
      seen = g_clock.periods();
      read_servos(kReplyWindow_us);
      app.tick();
    }
  }
}

// The device firmware for QEMU's MPS2 boards: the application with its link on UART0 (give
// QEMU -serial pty and the host tool the printed pseudo-terminal), modelled arms (the boards
// have none), and the weight slots in RAM with flash rules (the boards' code memory has no
// flash controller). Runs until QEMU is stopped.
#include "mps2_device.hpp"
#include "turner/control/bilateral_controller.hpp"
#include "turner/firmware/application.hpp"
#include "turner/firmware/serial_transport.hpp"
#include "turner/hal/console.hpp"
#include "turner/hal/cortex_m/cmsdk_uart.hpp"
#include "turner/hal/cortex_m/systick_clock.hpp"
#include "turner/hal/model/model_joint_bus.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/robot/crane_x7.hpp"

namespace {

using namespace turner;

hal::cortex_m::SysTickClock g_clock;

}  // namespace

extern "C" void SysTick_Handler() { g_clock.on_interrupt(); }

int main() {
  static control::BilateralController controller;
  if (controller.configure(control::paper_config())) return 1;
  const PerJoint<float> start = {0.0f, -0.2f, 0.0f, -2.1f, 0.0f, -0.7f, 0.0f, 0.0f};
  static hal::model::ModelJointBus bus(controller.config().leader, controller.config().follower, start,
                                       crane_x7::kControlPeriod_s);
  hal::RamFlash& flash = mps2::erased_slots();
  static hal::cortex_m::CmsdkUart uart(hal::cortex_m::kMps2Uart0);
  uart.start(16);
  static firmware::SerialTransport<hal::cortex_m::CmsdkUart> transport(uart);
  static firmware::DeviceEngine engine;
  static firmware::ModelStore<hal::RamFlash, firmware::DeviceEngine> store(flash, mps2::kSlotBytes, engine,
                                                                           firmware::kEngineCapacity);
  using App = firmware::Application<hal::model::ModelJointBus, firmware::SerialTransport<hal::cortex_m::CmsdkUart>,
                                    hal::RamFlash, hal::cortex_m::SysTickClock>;
  static App app(bus, transport, store, engine, g_clock, controller, mps2::kKind);
  if (!app.start()) return 1;
  constexpr char kReady[] = "turner firmware: device on UART0, 2 ms loop running\n";
  hal::console_write({kReady, sizeof kReady - 1});
  g_clock.start();
  std::uint32_t seen = g_clock.periods();
  for (;;) {
    app.poll();
    if (g_clock.periods() != seen) {
      seen = g_clock.periods();
      app.tick();
    }
  }
}

// The host device's main loop: the firmware application paced by the host clock, its link
// served between ticks; begin() starts each period before the tick (a Dynamixel bus reads
// the servos there) and advance() ends it (the SIL plant moves one control period, in
// lock-step, as the servos' one-period delay has it).
#pragma once

#include <poll.h>

#include <atomic>
#include <chrono>
#include <ctime>

#include "turner/firmware/application.hpp"
#include "turner/hal/sil/file_flash.hpp"
#include "turner/hal/sil/host_clock.hpp"

namespace turner::device {

inline constexpr std::size_t kSlotBytes = 256 * 1024;
inline constexpr std::size_t kSectorBytes = 4096;

struct DeviceParts {
  hal::sil::FileFlash& flash;
  const control::ControllerConfig& config;
  double seconds;  // 0: until stopped
  const std::atomic<bool>& stop;
};

template <hal::JointBus Bus, firmware::Transport Link, typename Begin, typename Advance>
int run_device(Bus& bus, Begin begin, Advance advance, Link& link, int link_fd, const DeviceParts& parts) {
  using App = firmware::Application<Bus, Link, hal::sil::FileFlash, hal::sil::HostClock>;
  auto controller = std::make_unique<control::BilateralController>();
  if (controller->configure(parts.config)) throw std::runtime_error("the SIL controller configuration was refused");
  auto engine = std::make_unique<firmware::DeviceEngine>();
  auto store = std::make_unique<typename App::Store>(parts.flash, kSlotBytes, *engine, firmware::kEngineCapacity);
  const hal::sil::HostClock clock;
  auto app = std::make_unique<App>(bus, link, *store, *engine, clock, *controller, wire::DeviceKind::sil);
  begin(clock);
  if (!app->start()) throw std::runtime_error("the arms did not report their angles");

  std::uint32_t next = clock.periods() + 1;
  const std::uint32_t last = parts.seconds > 0 ? next + static_cast<std::uint32_t>(parts.seconds / 0.002) : 0;
  while (!parts.stop.load() && (last == 0 || next < last)) {
    for (;;) {
      app->poll();
      const auto wait = clock.period_start(next) - hal::sil::HostClock::Clock::now();
      if (wait <= std::chrono::nanoseconds::zero()) break;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
      const timespec timeout{0, static_cast<long>(std::min<long long>(ns, 500'000))};
      pollfd p{link_fd, POLLIN, 0};
      ppoll(&p, 1, &timeout, nullptr);
    }
    begin(clock);
    app->tick();
    advance();
    // Fallen behind by more than a few periods (a stalled host): skip ahead rather than
    // tick in a burst; the application counts the skipped periods as overruns.
    const std::uint32_t now = clock.periods();
    next = now >= next + 5 ? now + 1 : next + 1;
  }
  return 0;
}

}  // namespace turner::device

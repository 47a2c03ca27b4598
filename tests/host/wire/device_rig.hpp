// The firmware application in a test: modelled arms, RAM flash, a clock the test moves, and
// a packet pipe in place of the link (or serial_pipe.hpp's, through the serial framing), with
// a host side that numbers requests as the tool does. Everything the device replies is kept
// for inspection.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "turner/control/bilateral_controller.hpp"
#include "turner/firmware/application.hpp"
#include "turner/hal/model/model_joint_bus.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/hal/sil/packet_pipe.hpp"
#include "turner/wire/messages.hpp"

namespace turner::testing {

using hal::sil::ManualClock;
using hal::sil::PacketPipe;
static_assert(firmware::Transport<PacketPipe>);

inline constexpr std::size_t kSectorBytes = 4096;
inline constexpr std::size_t kSlotBytes = 128 * 1024;

// Flash that outlives a device: a power loss and a reboot build a new DeviceRig on it.
struct Flash {
  alignas(8) std::array<std::uint8_t, firmware::kSlotCount * kSlotBytes> bytes{};
  Flash() { bytes.fill(0xFF); }
};

template <hal::NvStorage Storage = hal::RamFlash, firmware::Transport Pipe = PacketPipe>
struct DeviceRig {
  using App = firmware::Application<hal::model::ModelJointBus, Pipe, Storage, ManualClock>;

  explicit DeviceRig(Storage& s)
      : storage(s),
        bus(control::paper_config().leader, control::paper_config().follower, kStart, crane_x7::kControlPeriod_s),
        store(storage, kSlotBytes, engine, firmware::kEngineCapacity) {
    if (controller.configure(control::paper_config())) throw std::logic_error("paper config refused");
    app = std::make_unique<App>(bus, pipe, store, engine, clock, controller, wire::DeviceKind::sil);
    if (!app->start()) throw std::logic_error("the modelled arms did not answer");
  }

  static constexpr PerJoint<float> kStart = {0.0f, 0.3f, 0.0f, -1.2f, 0.0f, 0.4f, 0.0f, 0.3f};

  void tick(int n = 1) {
    for (int k = 0; k < n; ++k) {
      ++clock.period;
      clock.us += firmware::kPeriod_us;
      app->tick();
      app->poll();
    }
  }

  // One request, answered at once: the reply's message (without its sequence number).
  std::vector<std::uint8_t> request(std::span<const std::uint8_t> message) { return request_as(++sequence, message); }
  std::vector<std::uint8_t> request_as(std::uint8_t seq, std::span<const std::uint8_t> message) {
    std::vector<std::uint8_t> packet(message.size() + 1);
    packet[0] = seq;
    std::copy(message.begin(), message.end(), packet.begin() + 1);
    pipe.to_device.push_back(packet);
    app->poll();
    if (pipe.to_host.empty()) return {};
    std::vector<std::uint8_t> reply = pipe.to_host.back();
    pipe.to_host.clear();
    if (reply.empty() || reply[0] != seq) throw std::logic_error("reply with another sequence number");
    return {reply.begin() + 1, reply.end()};
  }

  template <typename Encode>
  std::vector<std::uint8_t> ask(Encode encode) {
    std::array<std::uint8_t, wire::kMaxPacketBytes> m{};
    const std::size_t n = encode(std::span<std::uint8_t>(m));
    return request(std::span<const std::uint8_t>(m.data(), n));
  }

  wire::Status status() {
    const auto s = wire::decode_status(ask([](auto out) { return wire::encode_bare(wire::MessageType::status, out); }));
    if (!s) throw std::logic_error("no status reply");
    return *s;
  }

  std::optional<wire::DeviceError> set_mode(wire::Mode m) {
    return wire::decode_error(ask([m](auto out) { return wire::encode_set_mode(m, out); }));
  }

  // The whole upload in chunks; the first error the device answers, or nothing.
  std::optional<wire::DeviceError> flash(std::span<const std::uint8_t> blob, std::size_t chunk = 1024) {
    const wire::UploadBegin begin{static_cast<std::uint32_t>(blob.size()), wire::upload_crc(blob)};
    if (auto e = wire::decode_error(ask([&](auto out) { return wire::encode(begin, out); }))) return e;
    for (std::size_t at = 0; at < blob.size(); at += chunk) {
      const wire::UploadChunk c{static_cast<std::uint32_t>(at), blob.subspan(at, std::min(chunk, blob.size() - at))};
      if (auto e = wire::decode_error(ask([&](auto out) { return wire::encode(c, out); }))) return e;
    }
    return commit();
  }

  std::optional<wire::DeviceError> commit() {
    return wire::decode_error(ask([](auto out) { return wire::encode_bare(wire::MessageType::upload_commit, out); }));
  }

  Storage& storage;
  ManualClock clock;
  Pipe pipe;
  hal::model::ModelJointBus bus;
  firmware::DeviceEngine engine;
  firmware::ModelStore<Storage, firmware::DeviceEngine> store;
  control::BilateralController controller;
  std::unique_ptr<App> app;
  std::uint8_t sequence = 0;
};

}  // namespace turner::testing

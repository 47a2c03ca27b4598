// The device in the SIL world: the firmware's Application — the class the boards run — over
// a rig's joint bus, RAM flash with the NOR rules, an in-process packet pipe and a clock moved
// one period per lock-step tick, with the host's side of the wire protocol (requests and
// heartbeats, as `turner logs` sends them). Autonomous trials and demonstrations both drive
// the arms through it, so both record what the device streams and end where its SAFE logic
// ends them.
//
// A period: the rig reads the plant (begin_period), the device ticks, the host heartbeats
// every kHeartbeatTicks periods, the device serves its link, its telemetry samples go to the
// caller, and the plant advances one period with the operator's hand on the leader.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "turner/control/bilateral_controller.hpp"
#include "turner/dataset/episode.hpp"
#include "turner/firmware/application.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/hal/sil/packet_pipe.hpp"
#include "turner/nn/model_blob.hpp"
#include "turner/robot/joints.hpp"
#include "turner/task/completion_time_detector.hpp"
#include "turner/wire/device_error.hpp"
#include "turner/wire/messages.hpp"

namespace turner::sil {

inline constexpr double kPeriod_s = 0.002;
// The device's weight slots.
inline constexpr std::size_t kSlotBytes = 256 * 1024;
inline constexpr std::size_t kSectorBytes = 4096;
// The host's heartbeat: every 100 ms, well inside the link timeout of autonomous mode.
inline constexpr std::uint32_t kHeartbeatTicks = 50;

// The episode is what the device streams: its telemetry samples taken in `mode` at 500 Hz,
// each also given to the t_f detector.
inline auto episode_recorder(dataset::Episode& e, task::CompletionTimeDetector& detector, wire::Mode mode) {
  return [&e, &detector, mode](const wire::TelemetrySample& s) {
    if (s.mode != mode) return;
    e.leader.push_back(s.leader);
    e.follower.push_back(s.follower);
    const auto t = static_cast<float>(static_cast<double>(e.follower.size() - 1) * kPeriod_s);
    detector.update(t, s.follower.theta[joint(1)], s.follower.omega[joint(2)], s.follower.tau[joint(2)]);
  };
}

// No hand on the leader: the robot alone, or arms left to come to rest.
inline constexpr auto kNoHand = [](double, const PerJoint<double>&, const PerJoint<double>&) {
  return PerJoint<double>{};
};

template <typename Engine, typename Rig>
class SilDevice {
  using App =
      firmware::Application<typename Rig::Bus, hal::sil::PacketPipe, hal::RamFlash, hal::sil::ManualClock, Engine>;
  using Store = typename App::Store;

 public:
  // The rig is the caller's and must outlive the device. capacity and slot_bytes: the largest
  // model the device takes, and the slots that hold it.
  SilDevice(Rig& rig, const control::ControllerConfig& config,
            const nn::ModelDims& capacity = firmware::kEngineCapacity, std::size_t slot_bytes = kSlotBytes)
      : rig_(rig),
        capacity_(capacity),
        slot_bytes_(slot_bytes),
        memory_(firmware::kSlotCount * slot_bytes, 0xFF),
        flash_(memory_, kSectorBytes),
        engine_(std::make_unique<Engine>()) {
    if (controller_.configure(config)) throw std::logic_error("the SIL controller configuration was refused");
  }

  // A fresh boot from the flash, as after power-up; the device then idles. Throws
  // std::runtime_error when the arms do not report their angles.
  void boot() {
    app_.reset();
    store_ = std::make_unique<Store>(flash_, slot_bytes_, *engine_, capacity_);
    app_ = std::make_unique<App>(rig_.bus(), pipe_, *store_, *engine_, clock_, controller_, wire::DeviceKind::sil);
    rig_.begin_period();
    if (!app_->start()) throw std::runtime_error("the SIL arms did not report their angles");
    // No period has passed: the first tick reads the angles boot read.
    angles_read_ = true;
    periods_ = 0;
    pipe_.telemetry.clear();
  }

  // Uploads the blob as `turner flash` does (after a boot) and checks the device reports it
  // active and confirmed. Throws std::runtime_error with the device's error.
  wire::ModelIdentity flash(std::span<const std::uint8_t> blob) {
    boot();
    const wire::UploadBegin begin{static_cast<std::uint32_t>(blob.size()), wire::upload_crc(blob)};
    request([&](auto out) { return wire::encode(begin, out); }, "upload_begin");
    const std::size_t chunk = pipe_.max_chunk();
    for (std::size_t at = 0; at < blob.size(); at += chunk) {
      const wire::UploadChunk c{static_cast<std::uint32_t>(at), blob.subspan(at, std::min(chunk, blob.size() - at))};
      request([&](auto out) { return wire::encode(c, out); }, "upload_chunk");
    }
    const auto reply =
        request([](auto out) { return wire::encode_bare(wire::MessageType::upload_commit, out); }, "upload_commit");
    const auto commit = wire::decode_commit_reply(reply);
    // The device names a model by the blob's own CRC (its identity), not the upload's.
    const auto view = nn::parse_model_blob(blob);
    if (!commit || !commit->active.present || !commit->active.confirmed || !view || commit->active.crc != view->crc) {
      throw std::runtime_error(
          fmt::format("the device did not make the flashed model its active one (reply of {} bytes, "
                      "present {}, confirmed {}, CRC {:08x} for {:08x})",
                      reply.size(), commit && commit->active.present, commit && commit->active.confirmed,
                      commit ? commit->active.crc : 0u, view ? view->crc : 0u));
    }
    return commit->active;
  }

  // Sends one request and returns the device's reply, less its sequence number. Throws
  // std::runtime_error naming `what` when the device refuses it.
  template <typename Encode>
  std::vector<std::uint8_t> request(Encode encode, const char* what) {
    std::vector<std::uint8_t> reply = ask(encode);
    if (const auto e = wire::decode_error(reply)) {
      char text[160];
      const std::size_t n = wire::describe(*e, text);
      throw std::runtime_error(std::string(what) + ": " + std::string(text, n));
    }
    return reply;
  }

  void set_mode(wire::Mode mode) {
    const std::string what = std::string("set_mode ") + wire::mode_name(mode);
    request([&](auto out) { return wire::encode_set_mode(mode, out); }, what.c_str());
  }

  // One control period; on_sample(const wire::TelemetrySample&) for each sample the device
  // streamed in it, hand(time, θ_l, θ̇_l) for the torque on the leader at each physics step.
  template <typename OnSample, typename Hand>
  void period(OnSample&& on_sample, Hand&& hand) {
    ++clock_.period;
    clock_.us += firmware::kPeriod_us;
    if (!angles_read_) rig_.begin_period();
    angles_read_ = false;
    app_->tick();
    if (periods_++ % kHeartbeatTicks == 0)
      ask([](auto out) { return wire::encode_bare(wire::MessageType::heartbeat, out); });
    app_->poll();
    for (const wire::TelemetrySample& s : pipe_.telemetry) on_sample(s);
    pipe_.telemetry.clear();
    rig_.advance(kPeriod_s, hand);
  }

  // Idle (which also leaves SAFE), then the arms held for the given periods with no hand on
  // them: they come to rest before the end image.
  void rest(int periods) {
    ask([](auto out) { return wire::encode_set_mode(wire::Mode::idle, out); });
    for (int k = 0; k < periods; ++k) period([](const wire::TelemetrySample&) {}, kNoHand);
  }

  [[nodiscard]] wire::Mode mode() const { return app_->mode(); }
  [[nodiscard]] wire::Status status() const { return app_->status(); }

 private:
  template <typename Encode>
  std::vector<std::uint8_t> ask(Encode encode) {
    std::array<std::uint8_t, wire::kMaxPacketBytes> m{};
    m[0] = ++sequence_;
    const std::size_t n = encode(std::span<std::uint8_t>(m).subspan(1));
    pipe_.to_device.emplace_back(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n + 1));
    app_->poll();
    if (pipe_.to_host.empty()) throw std::runtime_error("the device did not answer");
    std::vector<std::uint8_t> reply = std::move(pipe_.to_host.back());
    pipe_.to_host.clear();
    if (reply.empty() || reply[0] != sequence_) throw std::runtime_error("the device answered another request");
    return {reply.begin() + 1, reply.end()};
  }

  Rig& rig_;
  nn::ModelDims capacity_;
  std::size_t slot_bytes_;
  std::vector<std::uint8_t> memory_;
  hal::RamFlash flash_;
  hal::sil::PacketPipe pipe_;
  hal::sil::ManualClock clock_;
  control::BilateralController controller_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<App> app_;
  std::uint8_t sequence_ = 0;
  std::uint32_t periods_ = 0;  // since boot, for the heartbeat
  bool angles_read_ = false;   // boot has read the angles of the coming period
};

}  // namespace turner::sil

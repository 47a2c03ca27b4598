#include "turner/sil/autonomous_trial.hpp"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "turner/firmware/application.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/hal/sil/packet_pipe.hpp"
#include "turner/nn/float_lstm.hpp"
#include "turner/sil/dynamixel_rig.hpp"
#include "turner/sil/object_end.hpp"
#include "turner/sil/sil_config.hpp"
#include "turner/sil/sil_joint_bus.hpp"
#include "turner/sil/task_plan.hpp"
#include "turner/wire/device_error.hpp"

namespace turner::sil {
namespace {

constexpr double kPeriod_s = 0.002;
// The device's slots; the float comparison engine (four bytes a weight) gets slots to match.
constexpr std::size_t kSlotBytes = 256 * 1024;
constexpr std::size_t kFloatSlotBytes = 4 * kSlotBytes;
constexpr std::size_t kSectorBytes = 4096;
// The host's heartbeat while the device runs on its own: well inside the link timeout.
constexpr std::uint32_t kHeartbeatTicks = 50;

using FloatEngine = nn::FloatLstm<firmware::kEngineCapacity.layers, firmware::kEngineCapacity.units>;
constexpr nn::ModelDims kLargest{nn::kMaxLayers, nn::kMaxUnits};
using LargeFixedEngine = nn::FixedLstm<kLargest.layers, kLargest.units>;
using LargeFloatEngine = nn::FloatLstm<kLargest.layers, kLargest.units>;

std::string describe(const wire::DeviceError& e) {
  char text[160];
  const std::size_t n = wire::describe(e, text);
  return std::string(text, n);
}

// The blade at its resting pose above the plate, in the arm's in-plane posture family: where
// every demonstration starts.
PerJoint<double> home_posture(const BladeKinematics& kinematics) {
  const BladeWaypoint h = TaskPlan::home();
  PerJoint<double> seed{0.0, -0.2, 0.0, -2.1, 0.0, 0.35, 0.0, kGripperClosed_rad};
  const auto q = kinematics.inverse(blade_pose({h.x_m, h.y_m, h.z_m}, h.yaw_rad, h.pitch_rad, h.roll_rad), seed);
  if (!q) throw std::logic_error("the resting pose is out of the follower's reach");
  PerJoint<double> out = *q;
  out[joint(3)] = 0.0;
  out[joint(8)] = kGripperClosed_rad;
  return out;
}

}  // namespace

// What does not depend on the engine, and the device that does.
struct AutonomousDevice::Parts {
  virtual ~Parts() = default;
  virtual wire::ModelIdentity flash(std::span<const std::uint8_t> blob) = 0;
  virtual AutonomousOutcome run(SilSession& session, const AutonomousSpec& spec) = 0;
};

namespace {

template <typename Engine, typename Rig>
class Device final : public AutonomousDevice::Parts {
  using App =
      firmware::Application<typename Rig::Bus, hal::sil::PacketPipe, hal::RamFlash, hal::sil::ManualClock, Engine>;
  using Store = typename App::Store;

 public:
  Device(SilSession& session, const nn::ModelDims& capacity, std::size_t slot_bytes, const ServoParameters& servos)
      : capacity_(capacity),
        slot_bytes_(slot_bytes),
        memory_(firmware::kSlotCount * slot_bytes, 0xFF),
        flash_(memory_, kSectorBytes),
        rig_(session.world(), servos),
        engine_(std::make_unique<Engine>()),
        home_(home_posture(session.kinematics())) {
    if (const auto error = controller_.configure(session.controller_config())) {
      throw std::logic_error("the SIL controller configuration was refused");
    }
    if constexpr (requires { rig_.connect(); }) rig_.connect();
  }

  wire::ModelIdentity flash(std::span<const std::uint8_t> blob) override {
    boot();
    const wire::UploadBegin begin{static_cast<std::uint32_t>(blob.size()), wire::upload_crc(blob)};
    expect_ok(ask([&](auto out) { return wire::encode(begin, out); }), "upload_begin");
    const std::size_t chunk = pipe_.max_chunk();
    for (std::size_t at = 0; at < blob.size(); at += chunk) {
      const wire::UploadChunk c{static_cast<std::uint32_t>(at), blob.subspan(at, std::min(chunk, blob.size() - at))};
      expect_ok(ask([&](auto out) { return wire::encode(c, out); }), "upload_chunk");
    }
    const auto reply = ask([](auto out) { return wire::encode_bare(wire::MessageType::upload_commit, out); });
    expect_ok(reply, "upload_commit");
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

  AutonomousOutcome run(SilSession& session, const AutonomousSpec& spec) override {
    World& world = session.world();
    world.reset(home_, home_, spec.position, spec.object_yaw_rad);
    world.remove_leader();
    rig_.reset();
    dataset::Episode e;
    e.id = spec.id;
    e.source = dataset::EpisodeSource::autonomous;
    e.object = std::string(object_name(world.object().kind));
    e.mass_kg = world.object().mass_kg;
    e.seed = spec.seed;
    e.rate_hz = 1.0 / kPeriod_s;
    e.command = {spec.position.x_m, spec.position.y_m, spec.commanded_T_s};
    if (session.has_cameras()) {
      e.start_image = session.capture(CameraView::plate);
      const auto seen = session.locate(e.start_image);
      if (!seen) throw std::runtime_error("trial " + spec.id + ": the plate camera sees no object");
      e.command.x_m = seen->x_m;
      e.command.y_m = seen->y_m;
    }

    // A fresh boot for every trial: the device starts from its flash, as after power-up.
    boot();
    const wire::TaskCommand task{static_cast<float>(e.command.x_m), static_cast<float>(e.command.y_m),
                                 static_cast<float>(spec.commanded_T_s)};
    expect_ok(ask([&](auto out) { return wire::encode_set_task(task, out); }), "set_task");
    expect_ok(ask([](auto out) { return wire::encode_set_telemetry(1, out); }), "set_telemetry");
    expect_ok(ask([](auto out) { return wire::encode_set_mode(wire::Mode::autonomous, out); }), "set_mode autonomous");

    task::CompletionTimeDetector detector(sil_completion_time_parameters(session.controller_config()));
    dataset::Episode::Truth truth{spec.position.x_m, spec.position.y_m, -1.0, false};
    const auto ticks = static_cast<std::size_t>(std::ceil((spec.commanded_T_s + kAfterPut_s) / kPeriod_s));
    e.leader.reserve(ticks);
    e.follower.reserve(ticks);
    const double t0 = world.time();
    pipe_.telemetry.clear();
    for (std::size_t k = 0; k < ticks && app_->mode() == wire::Mode::autonomous; ++k) {
      ++clock_.period;
      clock_.us += firmware::kPeriod_us;
      rig_.begin_period();
      app_->tick();
      if (k % kHeartbeatTicks == 0) ask([](auto out) { return wire::encode_bare(wire::MessageType::heartbeat, out); });
      app_->poll();
      // The episode is what the device streams: its telemetry at 500 Hz.
      for (const wire::TelemetrySample& s : pipe_.telemetry) {
        if (s.mode != wire::Mode::autonomous) continue;
        e.leader.push_back(s.leader);
        e.follower.push_back(s.follower);
        const auto t = static_cast<float>(static_cast<double>(e.follower.size() - 1) * kPeriod_s);
        detector.update(t, s.follower.theta[joint(1)], s.follower.omega[joint(2)], s.follower.tau[joint(2)]);
      }
      pipe_.telemetry.clear();
      rig_.advance(kPeriod_s,
                   [](double, const PerJoint<double>&, const PerJoint<double>&) { return PerJoint<double>{}; });
      if (truth.object_tray_contact_s < 0.0 && world.object_touches_tray())
        truth.object_tray_contact_s = world.time() - t0;
      if (truth.turner_tray_contact_s < 0.0 && world.turner_touches_tray())
        truth.turner_tray_contact_s = world.time() - t0;
    }
    AutonomousOutcome out;
    const wire::Status status = app_->status();
    out.final_mode = status.mode;
    out.safe_reason = status.safe_reason;
    out.overruns = status.overruns;
    out.joint_fault = status.joint_fault;
    out.bus_cycle_us = status.bus_cycle_us;
    // The arms come to rest (held, or in SAFE's damping) before the end image.
    ask([](auto o) { return wire::encode_set_mode(wire::Mode::idle, o); });
    for (int k = 0; k < 150; ++k) {
      ++clock_.period;
      clock_.us += firmware::kPeriod_us;
      rig_.begin_period();
      app_->tick();
      app_->poll();
      rig_.advance(kPeriod_s,
                   [](double, const PerJoint<double>&, const PerJoint<double>&) { return PerJoint<double>{}; });
    }
    truth.object_on_tray = world.object_rests_on_tray();
    e.truth = truth;
    out.object_end = object_end(world);
    e.measured_completion_time_s = detector.completion_time() ? static_cast<double>(*detector.completion_time()) : -1.0;
    if (session.has_cameras()) {
      e.success = session.judge_tray(e.end_image);
    } else {
      e.success = truth.object_on_tray;
    }
    // A trial the simulator restarted proves nothing either way: never a success, never data.
    if (out.object_end == "unstable") e.success = false;
    out.episode = std::move(e);
    return out;
  }

 private:
  void boot() {
    app_.reset();
    store_ = std::make_unique<Store>(flash_, slot_bytes_, *engine_, capacity_);
    app_ = std::make_unique<App>(rig_.bus(), pipe_, *store_, *engine_, clock_, controller_, wire::DeviceKind::sil);
    rig_.begin_period();
    if (!app_->start()) throw std::runtime_error("the SIL arms did not report their angles");
  }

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

  static void expect_ok(const std::vector<std::uint8_t>& reply, const char* what) {
    if (const auto e = wire::decode_error(reply)) throw std::runtime_error(std::string(what) + ": " + describe(*e));
  }

  nn::ModelDims capacity_;
  std::size_t slot_bytes_;
  std::vector<std::uint8_t> memory_;
  hal::RamFlash flash_;
  hal::sil::PacketPipe pipe_;
  hal::sil::ManualClock clock_;
  Rig rig_;
  control::BilateralController controller_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<Store> store_;
  std::unique_ptr<App> app_;
  PerJoint<double> home_;
  std::uint8_t sequence_ = 0;
};

template <typename Engine>
std::unique_ptr<AutonomousDevice::Parts> make_device(SilSession& session, JointPath joints,
                                                     const nn::ModelDims& capacity, std::size_t slot_bytes,
                                                     const ServoParameters& servos) {
  if (joints == JointPath::dynamixel) {
    return std::make_unique<Device<Engine, DynamixelRig>>(session, capacity, slot_bytes, servos);
  }
  return std::make_unique<Device<Engine, SilRig>>(session, capacity, slot_bytes, servos);
}

}  // namespace

AutonomousDevice::AutonomousDevice(SilSession& session, InferencePath path, const nn::ModelDims& model,
                                   JointPath joints, const ServoParameters& servos)
    : session_(session) {
  const bool embedded =
      model.layers <= firmware::kEngineCapacity.layers && model.units <= firmware::kEngineCapacity.units;
  const bool fixed = path == InferencePath::fixed_point;
  // The paper's 8 × 200 model: about 1.3 MB in int8, 5 MB in float.
  constexpr std::size_t kLargeSlotBytes = 32 * kSlotBytes;
  if (embedded) {
    if (fixed)
      parts_ = make_device<firmware::DeviceEngine>(session, joints, firmware::kEngineCapacity, kSlotBytes, servos);
    else
      parts_ = make_device<FloatEngine>(session, joints, firmware::kEngineCapacity, kFloatSlotBytes, servos);
  } else {
    if (fixed)
      parts_ = make_device<LargeFixedEngine>(session, joints, kLargest, kLargeSlotBytes, servos);
    else
      parts_ = make_device<LargeFloatEngine>(session, joints, kLargest, kLargeSlotBytes, servos);
  }
}

AutonomousDevice::~AutonomousDevice() = default;

wire::ModelIdentity AutonomousDevice::flash(std::span<const std::uint8_t> blob) { return parts_->flash(blob); }

AutonomousOutcome AutonomousDevice::run(const AutonomousSpec& spec) { return parts_->run(session_, spec); }

}  // namespace turner::sil

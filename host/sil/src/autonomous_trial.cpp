#include "turner/sil/autonomous_trial.hpp"

#include <cmath>
#include <stdexcept>

#include "sil_device.hpp"
#include "turner/nn/float_lstm.hpp"
#include "turner/sil/dynamixel_rig.hpp"
#include "turner/sil/object_end.hpp"
#include "turner/sil/sil_config.hpp"
#include "turner/sil/sil_joint_bus.hpp"
#include "turner/sil/task_plan.hpp"

namespace turner::sil {
namespace {

// The float comparison engine (four bytes a weight) gets slots to match the device's.
constexpr std::size_t kFloatSlotBytes = 4 * kSlotBytes;

using FloatEngine = nn::FloatLstm<firmware::kEngineCapacity.layers, firmware::kEngineCapacity.units>;
constexpr nn::ModelDims kLargest{nn::kMaxLayers, nn::kMaxUnits};
using LargeFixedEngine = nn::FixedLstm<kLargest.layers, kLargest.units>;
using LargeFloatEngine = nn::FloatLstm<kLargest.layers, kLargest.units>;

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
 public:
  Device(SilSession& session, const nn::ModelDims& capacity, std::size_t slot_bytes, const ServoParameters& servos)
      : rig_(session.world(), servos),
        device_(rig_, session.controller_config(), capacity, slot_bytes),
        home_(home_posture(session.kinematics())) {
    if constexpr (requires { rig_.connect(); }) rig_.connect();
  }

  wire::ModelIdentity flash(std::span<const std::uint8_t> blob) override { return device_.flash(blob); }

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
    device_.boot();
    const wire::TaskCommand task{static_cast<float>(e.command.x_m), static_cast<float>(e.command.y_m),
                                 static_cast<float>(spec.commanded_T_s)};
    device_.request([&](auto out) { return wire::encode_set_task(task, out); }, "set_task");
    device_.request([](auto out) { return wire::encode_set_telemetry(1, out); }, "set_telemetry");
    device_.set_mode(wire::Mode::autonomous);

    task::CompletionTimeDetector detector(sil_completion_time_parameters(session.controller_config()));
    dataset::Episode::Truth truth{spec.position.x_m, spec.position.y_m, -1.0, false};
    const auto ticks = static_cast<std::size_t>(std::ceil((spec.commanded_T_s + kAfterPut_s) / kPeriod_s));
    e.leader.reserve(ticks);
    e.follower.reserve(ticks);
    const double t0 = world.time();
    const auto record = episode_recorder(e, detector, wire::Mode::autonomous);
    for (std::size_t k = 0; k < ticks && device_.mode() == wire::Mode::autonomous; ++k) {
      device_.period(record, kNoHand);
      if (truth.object_tray_contact_s < 0.0 && world.object_touches_tray())
        truth.object_tray_contact_s = world.time() - t0;
      if (truth.turner_tray_contact_s < 0.0 && world.turner_touches_tray())
        truth.turner_tray_contact_s = world.time() - t0;
    }
    AutonomousOutcome out;
    const wire::Status status = device_.status();
    out.final_mode = status.mode;
    out.safe_reason = status.safe_reason;
    out.overruns = status.overruns;
    out.joint_fault = status.joint_fault;
    out.bus_cycle_us = status.bus_cycle_us;
    // The arms come to rest (held, or in SAFE's damping) before the end image.
    device_.rest(kRestPeriods);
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
  // 0.3 s held before the end image.
  static constexpr int kRestPeriods = 150;

  Rig rig_;
  SilDevice<Engine, Rig> device_;
  PerJoint<double> home_;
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

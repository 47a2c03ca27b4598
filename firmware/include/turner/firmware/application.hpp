// The firmware application: the 2 ms control tick in the mode the host chose, the commands
// that choose it, model uploads, and telemetry; over the HAL concepts only, so the same code
// runs in the SIL process and on the Cortex-M boards.
//
// The caller runs poll() as often as it can and tick() once at the start of each control
// period (when clock.periods() has moved on). Deadline monitoring: a tick that takes longer
// than the period, or periods that passed without a tick, count as overruns; the worst tick
// time is kept. SAFE is entered on link loss in autonomous (kLinkTimeoutTicks), a bad model
// output, a joint fault, a torque held at its limit (kSaturatedTicksToSafe), kLateTicksToSafe
// late ticks in a row while an arm is being driven, a silent joint bus (kSilentTicksToSafe
// periods without both arms' angles), or a servo that reports an error (at the tick that
// reads it); only an explicit idle leaves it. A bus that names its servos puts the servo
// and the fault into the status. Once in SAFE with the angles missing, both arms get the
// gravity torque at their last angles: the servos would otherwise hold the last command.
//
// Memory: everything inside the object (about 3 KB plus the transport); no call allocates.
#pragma once

#include <cstring>

#include "turner/codec/crc32.hpp"
#include "turner/control/bilateral_controller.hpp"
#include "turner/firmware/arm_laws.hpp"
#include "turner/firmware/autonomous_policy.hpp"
#include "turner/firmware/device_engine.hpp"
#include "turner/firmware/model_store.hpp"
#include "turner/firmware/transport.hpp"
#include "turner/hal/joint_bus.hpp"
#include "turner/hal/tick_clock.hpp"
#include "turner/math/scalar.hpp"
#include "turner/wire/messages.hpp"
#include "turner/wire/telemetry.hpp"

namespace turner::firmware {

inline constexpr std::uint32_t kPeriod_us = 2000;
inline constexpr std::uint32_t kPeriod_ms = 2;
inline constexpr std::uint32_t kLinkTimeoutTicks = 125;  // 250 ms without a packet
inline constexpr std::uint32_t kLateTicksToSafe = 3;
inline constexpr std::uint32_t kSaturatedTicksToSafe = 50;  // 100 ms at the torque limit
inline constexpr std::uint32_t kSilentTicksToSafe = 5;
inline constexpr std::uint16_t kMaxDecimation = 500;

// Engine: the device's fixed-point engine; the SIL evaluation also runs the float engine
// here, to compare the two in closed loop under the same firmware.
template <hal::JointBus Bus, Transport Link, hal::NvStorage Storage, hal::TickClock Clock,
          BindableEngine Engine = DeviceEngine>
class Application {
 public:
  using Store = ModelStore<Storage, Engine>;

  // The controller must be configured; the store is booted by start().
  Application(Bus& bus, Link& link, Store& store, Engine& engine, const Clock& clock,
              control::BilateralController& controller, wire::DeviceKind kind)
      : bus_(bus), link_(link), store_(store), clock_(clock), controller_(controller), policy_(engine), kind_(kind) {}

  // Boots the model store and primes both arms' laws with their angles; false when the
  // joints do not answer.
  bool start() {
    store_.boot();
    laws_.configure(controller_.config());
    if (!bus_.read_angles(hal::Arm::leader, theta_leader_) || !bus_.read_angles(hal::Arm::follower, theta_follower_)) {
      return false;
    }
    laws_.reset(theta_leader_, theta_follower_);
    enter(wire::Mode::idle);
    last_period_ = clock_.periods();
    return true;
  }

  // Requests are read whether or not the last reply has gone out, so that a host that does not
  // read cannot hold up a command (SAFE among them); a reply still waiting for room when the
  // next request is answered is dropped and counted, and the host's resend gets it again.
  void poll() {
    const std::uint32_t now_ms = clock_.periods() * kPeriod_ms;
    if (reply_unsent_) send_reply(now_ms);
    for (;;) {
      const std::size_t n = link_.receive(rx_, now_ms);
      if (n == 0) break;
      handle(std::span<const std::uint8_t>(rx_, n), now_ms);
    }
    link_.flush(now_ms);
  }

  void tick() {
    const std::uint32_t begun_us = clock_.now_us();
    const std::uint32_t period = clock_.periods();
    const std::uint32_t missed = period - last_period_ > 1 ? period - last_period_ - 1 : 0;
    overruns_ += missed;
    last_period_ = period;
    ++ticks_;
    run_mode();
    if (mode_ == wire::Mode::autonomous && ticks_ - last_packet_tick_ > kLinkTimeoutTicks) {
      enter_safe(wire::SafeReason::link_lost);
    }
    send_telemetry(period * kPeriod_ms);
    const std::uint32_t used_us = clock_.now_us() - begun_us;
    if (used_us > worst_tick_us_) worst_tick_us_ = used_us;
    const bool late = missed > 0 || used_us > kPeriod_us;
    if (used_us > kPeriod_us) ++overruns_;
    late_in_row_ = late ? late_in_row_ + 1 : 0;
    if (late_in_row_ >= kLateTicksToSafe && (mode_ == wire::Mode::teleop || mode_ == wire::Mode::autonomous)) {
      enter_safe(wire::SafeReason::overruns);
    }
  }

  [[nodiscard]] wire::Status status() const {
    wire::Status s;
    s.mode = mode_;
    s.safe_reason = safe_reason_;
    s.model = store_.identity();
    s.task_set = task_set_;
    s.task = task_;
    s.ticks = ticks_;
    s.overruns = overruns_;
    s.worst_tick_us = worst_tick_us_;
    s.decimation = decimation_;
    s.telemetry_sent = telemetry_sent_;
    s.telemetry_dropped = telemetry_dropped_;
    s.link_errors = link_.errors();
    s.upload_received = store_.received();
    s.rollbacks = store_.rollbacks();
    s.joint_fault = joint_fault();
    if constexpr (hal::MeasuresBusCycle<Bus>) {
      s.bus_cycle_us = bus_.worst_cycle_us();
      s.bus_cycle_mean_us = bus_.mean_cycle_us();
    }
    s.replies_dropped = replies_dropped_;
    return s;
  }

  [[nodiscard]] wire::Mode mode() const { return mode_; }

 private:
  void run_mode() {
    PerJoint<float> leader{}, follower{};
    // Both arms are read, so that either bus can name its silent servo.
    const bool leader_read = bus_.read_angles(hal::Arm::leader, leader);
    const bool follower_read = bus_.read_angles(hal::Arm::follower, follower);
    if (!leader_read || !follower_read) {
      if (++silent_ticks_ >= kSilentTicksToSafe) enter_safe(wire::SafeReason::joints_silent);
      if (mode_ == wire::Mode::safe && silent_ticks_ >= kSilentTicksToSafe) {
        bus_.write_torques(hal::Arm::leader, laws_.gravity_torque(hal::Arm::leader));
        bus_.write_torques(hal::Arm::follower, laws_.gravity_torque(hal::Arm::follower));
      }
      return;
    }
    silent_ticks_ = 0;
    if constexpr (hal::ReportsJointFaults<Bus>) {
      const wire::JointFaultKind k = bus_.fault().kind;
      if (k == wire::JointFaultKind::hardware_error || k == wire::JointFaultKind::instruction_error) {
        enter_safe(wire::SafeReason::servo_fault);
      }
    }
    theta_leader_ = leader;
    theta_follower_ = follower;
    laws_.update(hal::Arm::leader, leader, applied_leader_);
    laws_.update(hal::Arm::follower, follower, applied_follower_);

    PerJoint<float> tau_leader = mode_ == wire::Mode::safe ? laws_.safe_torque(hal::Arm::leader)
                                                           : laws_.hold_torque(hal::Arm::leader, leader_hold_);
    PerJoint<float> tau_follower = laws_.safe_torque(hal::Arm::follower);
    control::LimitReport leader_limits{}, follower_limits{};
    switch (mode_) {
      case wire::Mode::idle: {
        const control::ArmStep& f = controller_.tick_follower(hold_, follower);
        tau_follower = f.tau_motor;
        follower_limits = f.limits;
        break;
      }
      case wire::Mode::teleop: {
        const control::BilateralStep& s = controller_.tick(leader, follower);  // eqs. (3)–(4)
        tau_leader = s.leader.tau_motor;
        tau_follower = s.follower.tau_motor;
        leader_limits = s.leader.limits;
        follower_limits = s.follower.limits;
        break;
      }
      case wire::Mode::autonomous: {
        if (policy_.tick(controller_.step().follower.response, controller_.config()) == PolicyStatus::bad_output) {
          enter_safe(wire::SafeReason::model_output);
          break;
        }
        const control::ArmStep& f = controller_.tick_follower(policy_.command(), follower);  // eq. (4)
        tau_follower = f.tau_motor;
        follower_limits = f.limits;
        break;
      }
      case wire::Mode::safe: break;
    }
    bus_.write_torques(hal::Arm::leader, tau_leader);
    bus_.write_torques(hal::Arm::follower, tau_follower);
    applied_leader_ = tau_leader;
    applied_follower_ = tau_follower;
    if (mode_ == wire::Mode::safe) return;
    if (leader_limits.faulted() || follower_limits.faulted()) {
      enter_safe(wire::SafeReason::joint_limit);
      return;
    }
    saturated_ticks_ =
        (leader_limits.torque_saturated | follower_limits.torque_saturated) != 0 ? saturated_ticks_ + 1 : 0;
    if (saturated_ticks_ >= kSaturatedTicksToSafe) enter_safe(wire::SafeReason::torque_limit);
  }

  void send_telemetry(std::uint32_t now_ms) {
    if (decimation_ == 0 || ticks_ % decimation_ != 0) return;
    wire::TelemetrySample s;
    s.sequence = telemetry_sequence_++;
    s.mode = mode_;
    // The leader of an episode: the operator's arm in teleop, the model's command in autonomous.
    s.has_leader = mode_ == wire::Mode::teleop || mode_ == wire::Mode::autonomous;
    s.follower = mode_ == wire::Mode::safe ? laws_.response(hal::Arm::follower) : controller_.step().follower.response;
    s.leader = mode_ == wire::Mode::teleop ? controller_.step().leader.response : policy_.command();
    if (link_.send_telemetry(s, now_ms)) {
      ++telemetry_sent_;
    } else {
      ++telemetry_dropped_;
    }
  }

  void enter(wire::Mode m) {
    switch (m) {
      case wire::Mode::idle:
        controller_.reset(theta_leader_, theta_follower_);
        hold_ = control::ArmResponse{theta_follower_, {}, {}};
        leader_hold_ = theta_leader_;
        break;
      case wire::Mode::teleop: controller_.reset(theta_leader_, theta_follower_); break;
      case wire::Mode::autonomous:
        policy_.start(controller_.step().follower.response,
                      nn::TaskCommand{task_.x_m, task_.y_m, task_.completion_time_s});
        break;
      case wire::Mode::safe: break;
    }
    if (m != wire::Mode::safe) {
      safe_reason_ = wire::SafeReason::none;
      safe_fault_ = wire::JointFault{};
      // Leaving SAFE forgets the servo errors; one that persists is reported again at once.
      if constexpr (hal::ReportsJointFaults<Bus>) bus_.clear_fault();
    }
    mode_ = m;
    saturated_ticks_ = 0;
    late_in_row_ = 0;
  }

  void enter_safe(wire::SafeReason reason) {
    if (mode_ == wire::Mode::safe) return;
    enter(wire::Mode::safe);
    safe_reason_ = reason;
    if constexpr (hal::ReportsJointFaults<Bus>) safe_fault_ = bus_.fault();
  }

  // The fault that put the device in SAFE while it is there (with what the bus has learnt of
  // it since, e.g. a hardware error's bits), else the bus's current one.
  [[nodiscard]] wire::JointFault joint_fault() const {
    if constexpr (hal::ReportsJointFaults<Bus>) {
      const wire::JointFault& now = bus_.fault();
      const bool same =
          now.kind == safe_fault_.kind && now.arm == safe_fault_.arm && now.servo_id == safe_fault_.servo_id;
      if (mode_ != wire::Mode::safe || same) return now;
    }
    return safe_fault_;
  }

  std::optional<wire::DeviceError> request_mode(wire::Mode m) {
    using wire::Mode;
    if (m == Mode::safe) {
      enter_safe(wire::SafeReason::commanded);
      return std::nullopt;
    }
    if (mode_ == Mode::safe && m != Mode::idle) {
      return wire::DeviceError{wire::ErrorCode::safe_latched, static_cast<std::uint32_t>(safe_reason_)};
    }
    if (m == Mode::idle || m == mode_) {
      if (m != mode_) enter(m);
      return std::nullopt;
    }
    if (mode_ != Mode::idle) {
      return wire::DeviceError{wire::ErrorCode::mode_refused, static_cast<std::uint32_t>(mode_),
                               static_cast<std::uint32_t>(m)};
    }
    if (m == Mode::autonomous) {
      if (!store_.has_model()) return wire::DeviceError{wire::ErrorCode::no_model};
      if (!task_set_) return wire::DeviceError{wire::ErrorCode::no_task};
      last_packet_tick_ = ticks_;
    }
    enter(m);
    return std::nullopt;
  }

  static std::optional<wire::DeviceError> check_task(const wire::TaskCommand& t) {
    const float values[3] = {t.x_m, t.y_m, t.completion_time_s};
    for (std::uint32_t k = 0; k < 3; ++k) {
      const bool finite = math::is_finite(values[k]);
      const bool in_range = k < 2 ? math::abs(values[k]) <= 1.0f : values[k] > 0.0f && values[k] <= 60.0f;
      if (!finite || !in_range) return wire::DeviceError{wire::ErrorCode::bad_task, k};
    }
    return std::nullopt;
  }

  void send_reply(std::uint32_t now_ms) {
    reply_unsent_ = !link_.send(std::span<const std::uint8_t>(reply_, reply_size_), now_ms);
  }

  void handle(std::span<const std::uint8_t> packet, std::uint32_t now_ms) {
    if (packet.empty()) return;  // no sequence number to answer with
    const std::uint8_t sequence = packet[0];
    const std::span<const std::uint8_t> message = packet.subspan(1);
    const std::uint32_t request_crc = codec::crc32(message);
    last_packet_tick_ = ticks_;
    // The same sequence number and message again is the host resending after a lost reply:
    // the request was done once, so only the reply is sent again. A new message under a reused
    // number is a new request. hello starts a session and always runs.
    const bool hello = !message.empty() && message[0] == static_cast<std::uint8_t>(wire::MessageType::hello);
    if (!hello && have_reply_ && sequence == last_sequence_ && request_crc == last_request_crc_ &&
        message.size() == last_request_bytes_) {
      send_reply(now_ms);
      return;
    }
    if (reply_unsent_) ++replies_dropped_;
    last_sequence_ = sequence;
    last_request_crc_ = request_crc;
    last_request_bytes_ = message.size();
    have_reply_ = true;
    reply_[0] = sequence;
    reply_size_ = 1 + answer(message, std::span<std::uint8_t>(reply_ + 1, sizeof reply_ - 1));
    send_reply(now_ms);
  }

  // Carries out one request: the length of its reply, written to out.
  std::size_t answer(std::span<const std::uint8_t> message, std::span<std::uint8_t> out) {
    const auto malformed = [&] {
      return wire::DeviceError{wire::ErrorCode::malformed, message.empty() ? 0u : message[0],
                               static_cast<std::uint32_t>(message.size())};
    };
    if (message.empty()) return wire::encode(malformed(), out);
    std::size_t n = 0;
    std::optional<wire::DeviceError> error;
    switch (static_cast<wire::MessageType>(message[0])) {
      case wire::MessageType::hello: {
        const auto m = wire::decode_hello(message);
        if (!m) {
          error = malformed();
        } else if (m->newest < wire::kOldestProtocolVersion) {
          error = wire::DeviceError{wire::ErrorCode::version_unsupported, m->newest, wire::kOldestProtocolVersion};
        } else if (m->oldest > wire::kProtocolVersion) {
          error = wire::DeviceError{wire::ErrorCode::version_unsupported, m->oldest, wire::kProtocolVersion};
        } else {
          wire::HelloReply r;
          r.version = m->newest < wire::kProtocolVersion ? m->newest : wire::kProtocolVersion;
          r.kind = kind_;
          r.max_chunk = link_.max_chunk();
          r.slot_capacity = static_cast<std::uint32_t>(store_.capacity());
          r.max_layers = static_cast<std::uint16_t>(kEngineCapacity.layers);
          r.max_units = static_cast<std::uint16_t>(kEngineCapacity.units);
          n = wire::encode(r, out);
        }
        break;
      }
      case wire::MessageType::status:
        n = message.size() == 1 ? wire::encode(status(), out) : 0;
        if (message.size() != 1) error = malformed();
        break;
      case wire::MessageType::heartbeat:
        if (message.size() != 1) error = malformed();
        break;
      case wire::MessageType::set_mode: {
        const auto m = wire::decode_set_mode(message);
        error = m ? request_mode(*m) : malformed();
        break;
      }
      case wire::MessageType::set_task: {
        const auto t = wire::decode_set_task(message);
        error = t ? check_task(*t) : malformed();
        if (!error) {
          task_ = *t;
          task_set_ = true;
        }
        break;
      }
      case wire::MessageType::set_telemetry: {
        const auto d = wire::decode_set_telemetry(message);
        if (!d) {
          error = malformed();
        } else if (*d > kMaxDecimation) {
          error = wire::DeviceError{wire::ErrorCode::bad_decimation, *d};
        } else {
          decimation_ = *d;
        }
        break;
      }
      case wire::MessageType::upload_begin: {
        const auto b = wire::decode_upload_begin(message);
        error = b ? store_.begin(b->size, b->crc) : malformed();
        if (!error) n = wire::encode_chunk_ack(0, out);
        break;
      }
      case wire::MessageType::upload_chunk: {
        const auto c = wire::decode_upload_chunk(message);
        if (!c) {
          error = malformed();
        } else if (c->bytes.size() > link_.max_chunk()) {
          // What hello promised, on every link: the serial receiver has room for a CAN chunk.
          error = wire::DeviceError{wire::ErrorCode::chunk_too_large, static_cast<std::uint32_t>(c->bytes.size()),
                                    link_.max_chunk()};
        } else {
          error = store_.write(c->offset, c->bytes);
        }
        if (!error) n = wire::encode_chunk_ack(c->offset + static_cast<std::uint32_t>(c->bytes.size()), out);
        break;
      }
      case wire::MessageType::upload_commit:
        if (message.size() != 1) {
          error = malformed();
        } else if (mode_ != wire::Mode::idle) {
          error = wire::DeviceError{wire::ErrorCode::not_idle, static_cast<std::uint32_t>(mode_)};
        } else {
          error = store_.commit();
          // The checks ran in this call; a tick that waited for them is not the arms' fault.
          late_in_row_ = 0;
        }
        if (!error) n = wire::encode(wire::CommitReply{store_.identity()}, out);
        break;
      default: error = wire::DeviceError{wire::ErrorCode::unknown_message, message[0]}; break;
    }
    if (error) return wire::encode(*error, out);
    return n != 0 ? n : wire::encode_bare(wire::MessageType::ack, out);
  }

  Bus& bus_;
  Link& link_;
  Store& store_;
  const Clock& clock_;
  control::BilateralController& controller_;
  AutonomousPolicy<Engine> policy_;
  ArmLaws laws_;
  wire::DeviceKind kind_;

  wire::Mode mode_ = wire::Mode::idle;
  wire::SafeReason safe_reason_ = wire::SafeReason::none;
  wire::JointFault safe_fault_{};
  control::ArmResponse hold_{};    // the follower's command in idle
  PerJoint<float> leader_hold_{};  // where the leader is held outside teleop
  PerJoint<float> theta_leader_{}, theta_follower_{};
  PerJoint<float> applied_leader_{}, applied_follower_{};
  bool task_set_ = false;
  wire::TaskCommand task_{};

  std::uint32_t ticks_ = 0;
  std::uint32_t last_period_ = 0;
  std::uint32_t overruns_ = 0;
  std::uint32_t worst_tick_us_ = 0;
  std::uint32_t late_in_row_ = 0;
  std::uint32_t saturated_ticks_ = 0;
  std::uint32_t silent_ticks_ = 0;
  std::uint32_t last_packet_tick_ = 0;

  std::uint16_t decimation_ = 0;
  std::uint16_t telemetry_sequence_ = 0;
  std::uint32_t telemetry_sent_ = 0;
  std::uint32_t telemetry_dropped_ = 0;
  std::uint32_t replies_dropped_ = 0;

  std::uint8_t rx_[wire::kMaxPacketBytes];
  std::uint8_t reply_[160];
  std::size_t reply_size_ = 0;
  // The replay cache: the last request's number, the CRC-32 and length of its message, and its
  // reply (reply_).
  std::uint8_t last_sequence_ = 0;
  std::uint32_t last_request_crc_ = 0;
  std::size_t last_request_bytes_ = 0;
  bool have_reply_ = false;
  bool reply_unsent_ = false;
};

}  // namespace turner::firmware

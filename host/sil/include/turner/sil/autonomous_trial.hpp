// An autonomous trial in the SIL world, as the paper runs one (Sec. IV-C, V-B): the object is
// placed, the plate camera takes the start image and (x, y) is derived from it, the host
// commands (x, y, T) and AUTONOMOUS mode, the firmware application — booted from its weight
// slots, with the model flashed through the upload protocol — drives the follower with the
// LSTM's leader prediction through eq. (4) until the run is over, the tray camera takes the
// end image, and the same measurements as for a demonstration label the episode.
//
// The device is the firmware's Application itself over the SIL joint bus, RAM flash and an
// in-process packet pipe; the host side speaks the wire protocol's messages to it, heartbeats
// included, so a trial fails exactly where the device would (SAFE on a bad output, a limit,
// a lost link).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "turner/dataset/episode.hpp"
#include "turner/firmware/device_engine.hpp"
#include "turner/sil/demonstration.hpp"
#include "turner/sil/servo.hpp"
#include "turner/wire/messages.hpp"

namespace turner::sil {

// The fixed-point engine the device carries, or the float engine for comparison.
enum class InferencePath : std::uint8_t { fixed_point, float32 };
// How the firmware reaches the arms: the SIL joint bus, or its Dynamixel driver against
// emulated servos over pseudo-terminals (DynamixelRig).
enum class JointPath : std::uint8_t { sil, dynamixel };

struct AutonomousSpec {
  std::string id;
  PlanarPosition position;  // where the object is put down
  double object_yaw_rad = 0.0;
  double commanded_T_s = 8.0;
  std::uint64_t seed = 0;
};

struct AutonomousOutcome {
  dataset::Episode episode;
  wire::Mode final_mode = wire::Mode::idle;
  wire::SafeReason safe_reason = wire::SafeReason::none;
  std::uint32_t overruns = 0;
  wire::JointFault joint_fault;    // from the device's status at the end of the run
  std::uint32_t bus_cycle_us = 0;  // the joint bus's worst cycle (Dynamixel path)
  // Where the object ended, from the simulation (for the report's failure analysis, never for
  // labels): "tray" (lying on it, the blade possibly still touching it), "plate" (never carried
  // off), "turner" (still on the blade), "dropped" (anywhere else),
  // "unstable" (MuJoCo restarted the simulation: the trial counts as failed).
  std::string object_end;
};

// How long a trial runs after AUTONOMOUS is entered: the commanded time, then what the
// demonstrations take after the put (press, pull out, retreat, settle).
inline constexpr double kAfterPut_s = 2.6;

class AutonomousDevice {
 public:
  // The device on the session's arms; it outlives its trials, its flash with it. Models up
  // to the embedded capacity run on the device's own engine; larger ones (the paper's
  // 8 × 200) on the same code at the blob format's full capacity, as a larger board would.
  // servos: the servo model between firmware and plant (e.g. a torque constant off by a
  // factor, to see how sensitive a model is to it).
  AutonomousDevice(SilSession& session, InferencePath path, const nn::ModelDims& model = firmware::kEngineCapacity,
                   JointPath joints = JointPath::sil, const ServoParameters& servos = crane_x7_servos());
  ~AutonomousDevice();
  AutonomousDevice(const AutonomousDevice&) = delete;
  AutonomousDevice& operator=(const AutonomousDevice&) = delete;

  // Uploads the blob as `turner flash` does and checks the device reports it active and
  // confirmed. Throws std::runtime_error with the device's error.
  wire::ModelIdentity flash(std::span<const std::uint8_t> blob);

  // Throws std::runtime_error when the device refuses the task or the mode.
  AutonomousOutcome run(const AutonomousSpec& spec);

  struct Parts;

 private:
  SilSession& session_;
  std::unique_ptr<Parts> parts_;
};

}  // namespace turner::sil

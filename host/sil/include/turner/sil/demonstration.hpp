// A demonstration in the SIL world, as the paper collects one (Sec. IV-A, V-A): the object is
// placed, the plate camera takes the start image, the operator scoops, carries and puts it
// under four-channel bilateral control run by the device in TELEOP mode — the firmware's
// Application, as for autonomous trials — the tray camera takes the end image, and the
// paper's measurements label the episode: success from the end image, (x, y) from the start
// image, t_f from θ2's reaction torque. The episode is the device's telemetry; a
// demonstration the device ends in SAFE (a joint past its velocity or angle limit, a torque
// held at its limit, a servo fault) is a failure.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "turner/control/controller_config.hpp"
#include "turner/dataset/episode.hpp"
#include "turner/sil/cameras.hpp"
#include "turner/sil/kinematics.hpp"
#include "turner/sil/operator.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/world.hpp"
#include "turner/task/completion_time_detector.hpp"
#include "turner/vision/hsv_mask.hpp"
#include "turner/vision/plate_calibration.hpp"
#include "turner/wire/messages.hpp"

namespace turner::sil {

struct DemonstrationSpec {
  std::string id;
  ObjectSpec object;
  PlanarPosition position;  // where the object really lies
  double object_yaw_rad = 0.0;
  double commanded_T_s = 8.0;
  std::uint64_t seed = 0;
  // Replaces the operator's own plan by a recorded leader motion, time-scaled: the
  // "same path, replayed faster" of a time-compressed demonstration.
  const JointTrajectory* replay = nullptr;
};

struct DemonstrationOutcome {
  dataset::Episode episode;
  // The device's mode at the end of the demonstration: teleop, or safe with its reason (the
  // episode then stops at the tick SAFE was entered and is a failure). Neither the episode
  // file nor the manifest has a field for it.
  wire::Mode final_mode = wire::Mode::teleop;
  wire::SafeReason safe_reason = wire::SafeReason::none;
  wire::JointFault joint_fault;  // from the device's status (Dynamixel path)
  // Where the object ended, from the simulation (object_end.hpp; never for labels).
  std::string object_end;
};

// How a human varies from trial to trial (timing as the paper measured for its operators:
// 0.17 s mean error, variance 0.46 s² at 4, 8 and 12 s; placement by a few millimetres).
OperatorStyle human_style(double commanded_T_s, std::mt19937_64& rng);

// The success rule on the tray image: 500 pixels of the paper's colour inside the tray,
// which at the 640×480 tray camera is 1.8 cm² of object on the tray (0.6 mm per pixel).
inline constexpr int kSuccessPixels = 500;
// What lies on the tray: the thickest object (the hamburger steak, 2 cm) with a margin.
inline constexpr double kOnTrayHeight_m = 0.03;
// The share of the object's pixels in the tray camera's view that must lie low over the
// tray: an object half on the tray, half on the plate's rim or above the gap between them,
// is not put (at most 49 % of it over the tray, in the operator's survey); one resting on the
// tray's lip and overhanging it is (88 %; 79 % for a pancake flipped by a 3 s put onto the
// lip, 13° from level; 71 % for one flipped onto the lip at 14°). One propped at 22° across
// the gap (69 %) is told apart by its tilt (kMaxTilt_rad), not by this share.
inline constexpr double kOnTrayShare = 0.6;
// How far from level a put object may lie: a pancake resting on the tray's floor and its
// 12 mm lip is tilted at most 8°; one propped against the hot plate's rim far more.
inline constexpr double kMaxTilt_rad = 15.0 * 3.14159265358979 / 180.0;
// The completion-time detector for these arms: pressing down on the tray makes θ2's reaction
// torque negative in the servos' angle convention; the tray lies at θ1 < −0.45 rad; θ2's
// observer is the follower's in the configuration.
task::CompletionTimeParameters sil_completion_time_parameters(const control::ControllerConfig& config);

class DynamixelRig;

class SilSession {
 public:
  // Builds the world for the object and calibrates the plate camera. Throws on a missing
  // EGL stack (the message names the packages) or an unknown object.
  explicit SilSession(const ObjectSpec& object, bool with_cameras = true);

  // Throws std::runtime_error when the arms do not report their angles or the device refuses
  // TELEOP.
  DemonstrationOutcome demonstrate(const DemonstrationSpec& spec);
  // The same demonstration with the firmware's Dynamixel driver between the device and the
  // arms: emulated servos over pseudo-terminals (the rig must be on this session's world).
  DemonstrationOutcome demonstrate(const DemonstrationSpec& spec, DynamixelRig& rig);

  [[nodiscard]] World& world() { return *world_; }
  [[nodiscard]] const control::ControllerConfig& controller_config() const { return config_; }
  [[nodiscard]] const vision::PlateCalibration& calibration() const { return calibration_; }
  [[nodiscard]] const BladeKinematics& kinematics() const { return *kinematics_; }

  // The plate image's object centroid in plate coordinates; nothing when no object is seen.
  [[nodiscard]] std::optional<PlanarPosition> locate(const vision::Image& plate_image) const;
  // The paper's rule on the tray image, counting only pixels whose depth puts them on the
  // tray: over its inner area, within kOnTrayHeight_m of its floor; and kOnTrayShare of the
  // object's pixels in view must lie low over the tray. A pancake still held on the turner
  // above the tray, lying beside it, or propped across the gap onto the plate's rim, is in the
  // picture but not on it.
  [[nodiscard]] bool judge_success(const Cameras::Rgbd& tray) const;
  // Takes the tray camera's colour and depth, judges them; the colour image is kept in image.
  bool judge_tray(vision::Image& image);
  [[nodiscard]] bool has_cameras() const { return cameras_ != nullptr; }
  // Throws std::logic_error in a session made without cameras.
  [[nodiscard]] vision::Image capture(CameraView view);

 private:
  template <typename Rig>
  DemonstrationOutcome demonstrate_on(const DemonstrationSpec& spec, Rig& rig);
  void calibrate_plate_camera();
  void settle(double seconds);

  std::unique_ptr<World> world_;
  std::unique_ptr<BladeKinematics> kinematics_;
  std::unique_ptr<Cameras> cameras_;
  control::ControllerConfig config_;
  vision::PlateCalibration calibration_;
  vision::Region tray_region_{};
};

}  // namespace turner::sil

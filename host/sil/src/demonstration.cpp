#include "turner/sil/demonstration.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sil_device.hpp"
#include "turner/sil/dynamixel_rig.hpp"
#include "turner/sil/object_end.hpp"
#include "turner/sil/sil_config.hpp"
#include "turner/sil/sil_joint_bus.hpp"
#include "turner/sil/task_plan.hpp"

namespace turner::sil {
namespace {

// After the plan ends the arms rest a moment so that the object settles before the end image.
constexpr double kSettle_s = 0.6;

// The least-squares plane z = a·x + b·y + c through points; its tilt from level.
class PlaneFit {
 public:
  void add(double x, double y, double z) {
    const double v[3] = {x, y, 1.0};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m_[r][c] += v[r] * v[c];
      rhs_[r] += v[r] * z;
    }
    ++n_;
  }
  [[nodiscard]] double tilt_rad() const {
    if (n_ < 3) return 0.0;
    Eigen::Matrix3d m;
    Eigen::Vector3d rhs;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = m_[r][c];
      rhs(r) = rhs_[r];
    }
    const Eigen::Vector3d p = m.ldlt().solve(rhs);
    return std::atan(std::hypot(p(0), p(1)));
  }

 private:
  double m_[3][3] = {};
  double rhs_[3] = {};
  std::size_t n_ = 0;
};

}  // namespace

OperatorStyle human_style(double commanded_T_s, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  OperatorStyle s;
  // The put lands at T·(1 + 0.021 + 0.078·z): over T = 4, 8, 12 s that is a mean error of
  // 0.17 s and a variance of 0.46 s², the paper's figures for its human demonstrators.
  s.put_time_s =
      std::clamp(commanded_T_s * (1.0 + 0.021 + 0.078 * normal(rng)), TaskPlan::kMinPutTime_s, TaskPlan::kMaxPutTime_s);
  s.placement_dx_m = 0.003 * normal(rng);
  s.placement_dy_m = 0.003 * normal(rng);
  s.lift_height_m = 0.08 + 0.008 * normal(rng);
  s.lift_pitch_rad = 0.25 + 0.03 * normal(rng);
  for (double& j : s.phase_jitter) j = std::clamp(0.08 * normal(rng), -0.2, 0.2);
  return s;
}

task::CompletionTimeParameters sil_completion_time_parameters(const control::ControllerConfig& config) {
  task::CompletionTimeParameters p;
  p.press_sign = -1.0f;
  p.put_theta1_rad = -0.45f;
  p.inertia_kgm2 = config.follower.inertia[joint(2)];
  p.cutoff_rad_s = config.cutoff_rad_s[joint(2)];
  p.period_s = config.period_s;
  return p;
}

SilSession::SilSession(const ObjectSpec& object, bool with_cameras)
    : world_(std::make_unique<World>(object)),
      kinematics_(std::make_unique<BladeKinematics>(world_->model(), world_->model(ArmSide::leader))),
      config_(sil_controller_config(*world_)) {
  // Checked here, so that a refused configuration is reported when the session is made.
  if (const auto error = control::validate(config_)) {
    char text[128];
    control::describe(*error, text);
    throw std::runtime_error(std::string("SIL controller configuration refused: ") + text);
  }
  if (with_cameras) {
    cameras_ = std::make_unique<Cameras>(*world_);
    tray_region_ = cameras_->tray_region(*world_);
    calibrate_plate_camera();
  }
}

void SilSession::settle(double seconds) {
  const int steps = static_cast<int>(seconds / World::kTimestep_s);
  for (int s = 0; s < steps; ++s) world_->step(PerJoint<double>{}, PerJoint<double>{}, PerJoint<double>{});
}

// The object at sixteen known positions over the plate, the arm out of the way.
void SilSession::calibrate_plate_camera() {
  const PerJoint<double> away{0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, kGripperClosed_rad};
  const auto start = kinematics_->inverse(blade_pose({TaskPlan::home().x_m, TaskPlan::home().y_m, TaskPlan::home().z_m},
                                                     0.0, TaskPlan::home().pitch_rad, 0.0),
                                          away);
  std::vector<vision::PixelPoint> pixels;
  std::vector<vision::PlanePoint> positions;
  for (const double dx : {-0.075, -0.025, 0.025, 0.075}) {
    for (const double dy : {-0.075, -0.025, 0.025, 0.075}) {
      const PlanarPosition p{kGridCenterX_m + dx, kGridCenterY_m + dy};
      world_->reset(start.value_or(away), start.value_or(away), p, 0.0);
      const vision::Mask mask = vision::binarise(cameras_->capture(*world_, CameraView::plate), vision::HsvRange{});
      if (mask.count == 0) continue;
      pixels.push_back({mask.cx, mask.cy});
      positions.push_back({p.x_m, p.y_m});
    }
  }
  calibration_ = vision::PlateCalibration::fit(pixels, positions);
}

std::optional<PlanarPosition> SilSession::locate(const vision::Image& plate_image) const {
  const vision::Mask mask = vision::binarise(plate_image, vision::HsvRange{});
  if (mask.count == 0) return std::nullopt;
  const vision::PlanePoint p = calibration_.to_plane({mask.cx, mask.cy});
  return PlanarPosition{p.x, p.y};
}

bool SilSession::judge_success(const Cameras::Rgbd& tray) const {
  // Colour says "pancake"; depth says where: only pixels whose surface lies over the tray's
  // inner area, at most kOnTrayHeight_m above its floor, count. An object still on the turner,
  // hanging over the tray's rim, on the table beside it or on the plate's edge in view is
  // not put. And most of what the camera sees of the object must lie low over the tray, not
  // on something else nor above the gap beside it, and it must lie flat (its surface, fitted
  // to the depth points, within kMaxTilt of level): one propped between the tray and the hot
  // plate's rim is not put; one leaning on the tray's low lip (at most 8° for a pancake), or
  // overhanging its edge a little, is.
  constexpr double kLipMargin_m = 0.005;
  const std::vector<Cameras::Point> at = cameras_->points(*world_, CameraView::tray, tray.depth_m);
  vision::Image on_tray = tray.image;
  const vision::Image colour = vision::mask_image(tray.image, vision::HsvRange{});
  PlaneFit plane;
  int seen = 0, on = 0;  // the object's pixels in view, and those lying low over the tray
  for (std::size_t i = 0; i < at.size(); ++i) {
    const bool inside = over_tray(at[i].x, at[i].y);
    const bool over = over_tray(at[i].x, at[i].y, kLipMargin_m);
    const double height = at[i].z - Tray::kSurfaceZ_m;
    // Height above what is beneath it: the hot plate, or the table (at z = 0).
    const double below = at[i].z - (over_plate(at[i].x, at[i].y) ? HotPlate::kSurfaceZ_m : 0.0);
    const bool low_over_tray = over && height < kOnTrayHeight_m + Tray::kLipHeight_m;
    if (!inside || height < -0.005 || height > kOnTrayHeight_m) std::fill_n(&on_tray.rgb[3 * i], 3, std::uint8_t{0});
    if (colour.rgb[3 * i] == 0) continue;
    ++seen;
    if (low_over_tray) ++on;
    if (low_over_tray || below < kOnTrayHeight_m) plane.add(at[i].x, at[i].y, at[i].z);
  }
  const int in_tray = vision::binarise(on_tray, vision::HsvRange{}, tray_region_).count;
  return in_tray >= kSuccessPixels && static_cast<double>(on) >= kOnTrayShare * static_cast<double>(seen) &&
         plane.tilt_rad() <= kMaxTilt_rad;
}

bool SilSession::judge_tray(vision::Image& image) {
  if (!cameras_) throw std::logic_error("this SIL session was made without cameras");
  Cameras::Rgbd tray = cameras_->capture_rgbd(*world_, CameraView::tray);
  const bool success = judge_success(tray);
  image = std::move(tray.image);
  return success;
}

vision::Image SilSession::capture(CameraView view) {
  if (!cameras_) throw std::logic_error("this SIL session was made without cameras");
  return cameras_->capture(*world_, view);
}

DemonstrationOutcome SilSession::demonstrate(const DemonstrationSpec& spec) {
  SilRig rig(*world_, crane_x7_servos());
  return demonstrate_on(spec, rig);
}

DemonstrationOutcome SilSession::demonstrate(const DemonstrationSpec& spec, DynamixelRig& rig) {
  rig.reset();
  return demonstrate_on(spec, rig);
}

template <typename Rig>
DemonstrationOutcome SilSession::demonstrate_on(const DemonstrationSpec& spec, Rig& rig) {
  if (spec.object.kind != world_->object().kind || spec.object.mass_kg != world_->object().mass_kg) {
    throw std::invalid_argument("demonstration " + spec.id + " asks for another object than this session's");
  }
  // Planning starts from the kinematics' reset state each trial: solvers warm-started from the
  // previous trial's state would make a trial depend on the ones run before it.
  kinematics_->reset();
  const BladeKinematics& kinematics = *kinematics_;
  std::mt19937_64 rng(spec.seed);
  const OperatorStyle style = human_style(spec.commanded_T_s, rng);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double tilt_gain = 1.0 + 0.1 * normal(rng);
  HandImpedance hand;
  hand.natural_frequency_rad_s = 12.0 + 1.0 * normal(rng);

  // The operator aims at the object where they see it.
  const TaskPlan plan(spec.position, style);
  // The follower's motion as the operator means it, and the leader motion that produces it;
  // a replay drives the leader along a recorded path as it is.
  const JointTrajectory motion = spec.replay != nullptr ? *spec.replay : plan_joint_motion(plan, kinematics, tilt_gain);
  const JointTrajectory leader = spec.replay != nullptr ? *spec.replay : leading_motion(plan, motion, config_.gains);
  Operator human(leader, OperatorModel(motion, kinematics, config_), hand);

  world_->reset(motion.start(), motion.start(), spec.position, spec.object_yaw_rad);
  dataset::Episode e;
  e.id = spec.id;
  e.source = dataset::EpisodeSource::demonstration;
  e.object = std::string(object_name(spec.object.kind));
  e.mass_kg = spec.object.mass_kg;
  e.seed = spec.seed;
  e.rate_hz = 1.0 / kPeriod_s;
  e.command.completion_time_s = spec.commanded_T_s;
  e.command.x_m = spec.position.x_m;
  e.command.y_m = spec.position.y_m;
  if (cameras_) {
    e.start_image = cameras_->capture(*world_, CameraView::plate);
    if (const auto seen = locate(e.start_image)) {
      e.command.x_m = seen->x_m;
      e.command.y_m = seen->y_m;
    }
  }

  // The device as the operator finds it: booted, streaming every tick, switched to TELEOP.
  SilDevice<firmware::DeviceEngine, Rig> device(rig, config_);
  try {
    device.boot();
    device.request([](auto out) { return wire::encode_set_telemetry(1, out); }, "set_telemetry");
    device.set_mode(wire::Mode::teleop);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error("demonstration " + spec.id + ": " + error.what());
  }
  task::CompletionTimeDetector detector(sil_completion_time_parameters(config_));
  dataset::Episode::Truth truth{spec.position.x_m, spec.position.y_m, -1.0, false};
  const double duration = motion.duration_s() + kSettle_s;
  const auto ticks = static_cast<std::size_t>(std::ceil(duration / kPeriod_s));
  e.leader.reserve(ticks);
  e.follower.reserve(ticks);
  const auto record = episode_recorder(e, detector, wire::Mode::teleop);
  const auto hand_torque = [&](double time, const PerJoint<double>& q, const PerJoint<double>& qd) {
    return human.torque(time, q, qd);
  };
  for (std::size_t k = 0; k < ticks && device.mode() == wire::Mode::teleop; ++k) {
    device.period(record, hand_torque);
    if (truth.object_tray_contact_s < 0.0 && world_->object_touches_tray())
      truth.object_tray_contact_s = world_->time();
    if (truth.turner_tray_contact_s < 0.0 && world_->turner_touches_tray())
      truth.turner_tray_contact_s = world_->time();
  }
  DemonstrationOutcome out;
  const wire::Status status = device.status();
  out.final_mode = status.mode;
  out.safe_reason = status.safe_reason;
  out.joint_fault = status.joint_fault;
  // In SAFE the operator lets go; the arms are held and the object settles before the image.
  if (out.final_mode != wire::Mode::teleop) device.rest(static_cast<int>(std::lround(kSettle_s / kPeriod_s)));
  truth.object_on_tray = world_->object_rests_on_tray();
  e.truth = truth;
  out.object_end = object_end(*world_);
  e.measured_completion_time_s = detector.completion_time() ? static_cast<double>(*detector.completion_time()) : -1.0;
  if (cameras_) {
    e.success = judge_tray(e.end_image);
  } else {
    e.success = truth.object_on_tray;
  }
  // A demonstration the device stopped is not one the operator finished: never a success.
  if (out.final_mode != wire::Mode::teleop) e.success = false;
  out.episode = std::move(e);
  return out;
}

}  // namespace turner::sil

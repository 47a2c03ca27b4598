#include "turner/sil/task_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "turner/math/min_jerk.hpp"
#include "turner/sil/mjcf.hpp"

namespace turner::sil {
namespace {

using math::min_jerk;

double lerp(double a, double b, double s) { return a + (b - a) * s; }

// Height of the blade centre when its bottom rests on a surface at z, pressed `press` into it
// (the operator's hand pushes a little; the contact stops the blade).
double resting(double surface_z, double press) { return surface_z + Turner::kBladeThickness_m / 2 - press; }

}  // namespace

const char* phase_name(TaskPhase p) {
  switch (p) {
    case TaskPhase::reach: return "reach";
    case TaskPhase::slide: return "slide";
    case TaskPhase::lift: return "lift";
    case TaskPhase::transport: return "transport";
    case TaskPhase::put: return "put";
    case TaskPhase::retreat: return "retreat";
    case TaskPhase::done: return "done";
  }
  return "unknown";
}

// Out of the plate camera's view, so that the start image shows the object alone.
BladeWaypoint TaskPlan::home() { return {0.31, 0.0, HotPlate::kSurfaceZ_m + 0.08, 0.0, 0.15, 0.0}; }

TaskPlan::TaskPlan(PlanarPosition object, const OperatorStyle& style) : put_time_s_(style.put_time_s) {
  if (!on_plate(object, 0.045)) {
    throw std::invalid_argument("object at (" + std::to_string(object.x_m) + ", " + std::to_string(object.y_m) +
                                ") m is off the hot plate");
  }
  if (!(style.put_time_s >= kMinPutTime_s && style.put_time_s <= kMaxPutTime_s)) {
    throw std::invalid_argument("completion time " + std::to_string(style.put_time_s) +
                                " s is outside what the plan supports (" + std::to_string(kMinPutTime_s) + " to " +
                                std::to_string(kMaxPutTime_s) + " s)");
  }
  const double T = style.put_time_s;
  const double* j = style.phase_jitter;
  // Each phase takes its share of the time to the put, but a person does not hurry the
  // delicate ones past a minimum: at short T the slack comes out of reaching, down to its own
  // minimum, and only then out of carrying (a hurried carry throws the object).
  // The put's descent turns the blade from the carry's tilt to tip down while it drops onto
  // the tray. Hurried, the follower's wrist and elbow (not led there, see leading_motion) lag
  // and overshoot, and the blade stalls above the tray while the object already lies on it, so
  // t_f comes late; its 0.6 s minimum, taken from the reach, lets blade and object land
  // together (docs/results/2026-12-17-sil-world.md).
  std::array<double, 5> share = {0.24 * (1 + j[0]), 0.20 * (1 + j[1]), 0.12 * (1 + j[2]), 0.32 * (1 + j[3]),
                                 0.12 * (1 + j[4])};
  constexpr std::array<double, 5> kMinimum_s = {0.5, 0.45, 0.5, 0.6, 0.6};
  const double total_share = share[0] + share[1] + share[2] + share[3] + share[4];
  std::array<double, 5> d{};
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = share[i] / total_share * T;
  double deficit = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] < kMinimum_s[i]) {
      deficit += kMinimum_s[i] - d[i];
      d[i] = kMinimum_s[i];
    }
  }
  const double from_reach = std::min(deficit, std::max(0.0, d[0] - kMinimum_s[0]));
  d[0] -= from_reach;
  d[3] -= deficit - from_reach;
  const double reach = d[0], slide = d[1], lift = d[2], transport = d[3], descend = d[4];

  const double px = object.x_m + style.placement_dx_m;
  const double py = object.y_m + style.placement_dy_m;
  const double plate = HotPlate::kSurfaceZ_m;
  const double half_blade = Turner::kBladeLength_m / 2;
  const double behind = px - 0.045 - half_blade - 0.01;  // blade centre with its tip 1 cm behind the object
  // The blade comes down behind the object tip first and is held pressed onto the plate as
  // it slides, so that its 1 mm edge stays under the object's edge.
  constexpr double kPress_m = 0.012;
  constexpr double kSlidePitch_rad = -0.05;
  const BladeWaypoint approach{behind, py, resting(plate, kPress_m), 0.0, kSlidePitch_rad, 0.0};
  const BladeWaypoint hover{behind, py, plate + 0.025, 0.0, kSlidePitch_rad, 0.0};
  // The slide pushes the object ahead to the far rim, where the rim holds it and the blade
  // wedges under it: the slide ends with the tip at the rim, wherever the object started.
  const double rim_x = HotPlate::kCenterX_m + HotPlate::kHalfX_m;
  const BladeWaypoint under{rim_x - 0.003 - half_blade, py, resting(plate, kPress_m), 0.0, kSlidePitch_rad, 0.0};
  // However fast, the object is lifted clear of the rim: in a hurry the arm lags the hand by
  // 3 to 4 cm in the lift, and a lift cut short leaves the blade below the rim when the carry
  // starts (at T = 3 s, 4 trials a cell: 34 of 72 succeed with the lift lowered by 40 %, 58 of
  // 72 with it whole). The carry then comes down to the hurried height, level, at the lifted
  // pitch: the less the turner has to move over the tray, the less the arms lag behind the hand.
  const double hurry = std::clamp((6.0 - T) / 3.0, 0.0, 1.0);
  const double hurried_height = style.lift_height_m * (1.0 - 0.4 * hurry);
  const BladeWaypoint lifted{under.x_m, py, plate + style.lift_height_m, 0.0, style.lift_pitch_rad, 0.0};

  // Over the tray the blade points away from the base, its tip just past the tray's centre so
  // that what slides off the tip lands in the middle.
  const double azimuth = std::atan2(Tray::kCenterY_m, Tray::kCenterX_m);
  const double ux = std::cos(azimuth);
  const double uy = std::sin(azimuth);
  const double tray_z = Tray::kSurfaceZ_m;
  const double over = -0.02;  // blade centre before the tray centre, along the blade
  const double carry_z = (1.0 - hurry) * (tray_z + 0.07) + hurry * (plate + hurried_height);
  const double carry_pitch = (1.0 - hurry) * 0.15 + hurry * style.lift_pitch_rad;
  const BladeWaypoint above_tray{
      Tray::kCenterX_m + over * ux, Tray::kCenterY_m + over * uy, carry_z, azimuth, carry_pitch, 0.0};
  constexpr double kPutPitch = -0.18;
  // Blade centre height at which the tip (half a blade ahead, pitched down) meets the tray.
  const double tip_drop = half_blade * std::sin(-kPutPitch);
  const BladeWaypoint touch{above_tray.x_m, above_tray.y_m, tray_z + tip_drop + 0.0005, azimuth, kPutPitch, 0.0};
  // The hand brings the turner down and keeps moving into the tray at a steady speed, so that
  // the tip and the object's edge meet the tray together, then presses on: aimed this far
  // below the surface, the push is what θ2's reaction torque shows (Sec. V-A).
  constexpr double kPutPress_m = 0.08;
  constexpr double kPutSpeed_m_s = 0.20;
  constexpr double kFinalApproach_m = 0.04;
  BladeWaypoint near_tray = touch;
  near_tray.z_m += kFinalApproach_m;
  BladeWaypoint pressed = touch;
  pressed.z_m -= kPutPress_m;
  const BladeWaypoint pulled{touch.x_m - 0.09 * ux, touch.y_m - 0.09 * uy, tray_z + 0.035, azimuth, -0.05, 0.0};
  const BladeWaypoint away{pulled.x_m, pulled.y_m, tray_z + 0.12, azimuth, 0.25, 0.0};

  segments_.push_back({0.0, 0.0, home(), home(), false, TaskPhase::reach, Profile::min_jerk, 0.0});
  // Touching down is not hurried: at least a quarter second, however fast the task.
  const double touch_down = std::max(0.25, 0.3 * reach);
  add(reach - touch_down, hover, TaskPhase::reach);
  add(touch_down, approach, TaskPhase::reach);
  add(slide, under, TaskPhase::slide);
  add(lift, lifted, TaskPhase::lift);
  add(transport, above_tray, TaskPhase::transport, true);
  const double final_approach_s = kFinalApproach_m / kPutSpeed_m_s;
  const double descend_s = std::max(0.15, descend - final_approach_s);
  const double descend_drop = above_tray.z_m - near_tray.z_m;
  add(descend_s, near_tray, TaskPhase::put, false, Profile::arrive_moving,
      kPutSpeed_m_s * descend_s / std::max(descend_drop, 1e-3));
  // Moving steadily into the tray, then slowing to a stop deeper down over 0.1 s.
  constexpr double kStop_s = 0.1;
  const double stop_depth = 0.5 * kPutSpeed_m_s * kStop_s;
  BladeWaypoint pressed_in = pressed;
  pressed_in.z_m += stop_depth;
  add((kFinalApproach_m + kPutPress_m - stop_depth) / kPutSpeed_m_s, pressed_in, TaskPhase::put, false,
      Profile::steady);
  add(kStop_s, pressed, TaskPhase::put, false, Profile::leave_moving, kPutSpeed_m_s * kStop_s / stop_depth);
  add(0.2, pressed, TaskPhase::put);
  // The hand eases off before pulling the turner out from under the object.
  add(0.35, touch, TaskPhase::retreat);
  add(0.6, pulled, TaskPhase::retreat);
  add(0.6, away, TaskPhase::retreat);
}

void TaskPlan::add(double duration_s, const BladeWaypoint& to, TaskPhase phase, bool around_base, Profile profile,
                   double end_rate) {
  const Segment& last = segments_.back();
  segments_.push_back({last.end_s, last.end_s + duration_s, last.to, to, around_base, phase, profile, end_rate});
}

BladeWaypoint TaskPlan::at(double t_s) const {
  const Segment* seg = &segments_.back();
  for (const Segment& s : segments_) {
    if (t_s < s.end_s) {
      seg = &s;
      break;
    }
  }
  const double length = seg->end_s - seg->start_s;
  const double u = length > 0.0 ? std::clamp((t_s - seg->start_s) / length, 0.0, 1.0) : 1.0;
  double s = u;
  if (seg->profile == Profile::min_jerk) {
    s = min_jerk(u);
  } else if (seg->profile == Profile::arrive_moving) {
    // Cubic from rest to the end rate r: s = (r − 2)u³ + (3 − r)u².
    const double r = seg->end_rate;
    s = (r - 2.0) * u * u * u + (3.0 - r) * u * u;
  } else if (seg->profile == Profile::leave_moving) {
    // Cubic from the rate r to rest: s = (r − 2)u³ + (3 − 2r)u² + r·u.
    const double r = seg->end_rate;
    s = (r - 2.0) * u * u * u + (3.0 - 2.0 * r) * u * u + r * u;
  }
  BladeWaypoint w{};
  if (seg->around_base) {
    const double r0 = std::hypot(seg->from.x_m, seg->from.y_m);
    const double r1 = std::hypot(seg->to.x_m, seg->to.y_m);
    const double a0 = std::atan2(seg->from.y_m, seg->from.x_m);
    const double a1 = std::atan2(seg->to.y_m, seg->to.x_m);
    const double r = lerp(r0, r1, s);
    const double a = lerp(a0, a1, s);
    w.x_m = r * std::cos(a);
    w.y_m = r * std::sin(a);
  } else {
    w.x_m = lerp(seg->from.x_m, seg->to.x_m, s);
    w.y_m = lerp(seg->from.y_m, seg->to.y_m, s);
  }
  w.z_m = lerp(seg->from.z_m, seg->to.z_m, s);
  // The profile is for where the blade goes; it turns from rest to rest in every segment.
  const double turn = min_jerk(u);
  w.yaw_rad = lerp(seg->from.yaw_rad, seg->to.yaw_rad, turn);
  w.pitch_rad = lerp(seg->from.pitch_rad, seg->to.pitch_rad, turn);
  w.roll_rad = lerp(seg->from.roll_rad, seg->to.roll_rad, turn);
  return w;
}

TaskPhase TaskPlan::phase(double t_s) const {
  for (const Segment& s : segments_) {
    if (t_s < s.end_s) return s.phase;
  }
  return TaskPhase::done;
}

}  // namespace turner::sil

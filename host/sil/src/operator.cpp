#include "turner/sil/operator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "turner/robot/crane_x7.hpp"

namespace turner::sil {
namespace {

constexpr double kPlanPeriod_s = 0.01;
constexpr double kGravity = 9.81;

// Horizontal acceleration of the planned blade path, by central differences.
std::array<double, 2> acceleration(const TaskPlan& plan, double t) {
  constexpr double h = 0.01;
  const BladeWaypoint a = plan.at(t - h);
  const BladeWaypoint b = plan.at(t);
  const BladeWaypoint c = plan.at(t + h);
  return {(a.x_m - 2 * b.x_m + c.x_m) / (h * h), (a.y_m - 2 * b.y_m + c.y_m) / (h * h)};
}

// max(x, 0) with the corner rounded over ±0.3 m/s²: a tilt that switches on with a kink
// would jerk the wrist.
double smooth_positive(double x) {
  constexpr double kRounding = 0.3;
  return 0.5 * (x + std::sqrt(x * x + kRounding * kRounding)) - 0.5 * kRounding;
}

// A Gaussian moving average (σ = 60 ms) over the plan's samples.
std::vector<double> smoothed(const std::vector<double>& x) {
  constexpr double kSigma_s = 0.06;
  const int half = static_cast<int>(3.0 * kSigma_s / kPlanPeriod_s);
  std::vector<double> weights(static_cast<std::size_t>(2 * half + 1));
  for (int j = -half; j <= half; ++j) {
    const double u = j * kPlanPeriod_s / kSigma_s;
    weights[static_cast<std::size_t>(j + half)] = std::exp(-0.5 * u * u);
  }
  std::vector<double> out(x.size(), 0.0);
  const auto n = static_cast<int>(x.size());
  for (int k = 0; k < n; ++k) {
    double sum = 0.0;
    double norm = 0.0;
    for (int j = -half; j <= half; ++j) {
      if (k + j < 0 || k + j >= n) continue;
      const double w = weights[static_cast<std::size_t>(j + half)];
      sum += w * x[static_cast<std::size_t>(k + j)];
      norm += w;
    }
    out[static_cast<std::size_t>(k)] = sum / norm;
  }
  return out;
}

}  // namespace

JointTrajectory::JointTrajectory(double sample_period_s, std::vector<PerJoint<double>> q)
    : period_(sample_period_s), q_(std::move(q)), qd_(q_.size()), qdd_(q_.size()) {
  const std::size_t n = q_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? n - 1 : k + 1;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      qd_[k][i] = (q_[b][i] - q_[a][i]) / (period_ * static_cast<double>(b - a));
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? n - 1 : k + 1;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      qdd_[k][i] = (qd_[b][i] - qd_[a][i]) / (period_ * static_cast<double>(b - a));
    }
  }
}

JointTrajectory::Sample JointTrajectory::at(double t_s) const {
  const double x = std::clamp(t_s / period_, 0.0, static_cast<double>(q_.size() - 1));
  const auto k = static_cast<std::size_t>(std::floor(x));
  const std::size_t k1 = std::min(k + 1, q_.size() - 1);
  const double f = x - static_cast<double>(k);
  Sample s{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    s.q[i] = q_[k][i] + f * (q_[k1][i] - q_[k][i]);
    s.qd[i] = qd_[k][i] + f * (qd_[k1][i] - qd_[k][i]);
    s.qdd[i] = qdd_[k][i] + f * (qdd_[k1][i] - qdd_[k][i]);
  }
  if (t_s >= duration_s()) {
    s.qd = {};
    s.qdd = {};
  }
  return s;
}

JointTrajectory plan_joint_motion(const TaskPlan& plan, const BladeKinematics& kinematics, double tilt_gain) {
  const auto samples = static_cast<std::size_t>(std::ceil(plan.duration_s() / kPlanPeriod_s)) + 1;
  // The tilt against inertia, first for every sample, then smoothed: a hand leans the turner
  // gradually, and a tilt that follows the acceleration's corners would jerk the wrist.
  std::vector<double> pitch(samples, 0.0);
  std::vector<double> roll(samples, 0.0);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kPlanPeriod_s;
    const TaskPhase phase = plan.phase(t);
    if (phase != TaskPhase::lift && phase != TaskPhase::transport && phase != TaskPhase::put) continue;
    const BladeWaypoint w = plan.at(t);
    // Lean the blade so that its normal lies along gravity minus the acceleration. Along the
    // blade only against inertia toward the tip: toward the heel, the heel holds the object.
    const auto a = acceleration(plan, t);
    const double along = a[0] * std::cos(w.yaw_rad) + a[1] * std::sin(w.yaw_rad);
    const double across = -a[0] * std::sin(w.yaw_rad) + a[1] * std::cos(w.yaw_rad);
    pitch[k] = tilt_gain * std::atan(smooth_positive(-along) / kGravity);
    roll[k] = -tilt_gain * std::atan(across / kGravity);
  }
  pitch = smoothed(pitch);
  roll = smoothed(roll);

  // The arm's in-plane posture family (θ5 = θ7 = 0 when the blade points away from the base):
  // the warm start that keeps the wrist out of its flipped solutions.
  PerJoint<double> seed{0.0, -0.2, 0.0, -2.1, 0.0, 0.35, 0.0, kGripperClosed_rad};
  std::vector<PerJoint<double>> q;
  q.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kPlanPeriod_s;
    BladeWaypoint w = plan.at(t);
    w.pitch_rad += pitch[k];
    w.roll_rad += roll[k];
    // Where the wrist runs out of range the hand tilts the turner only as far as it goes.
    std::optional<PerJoint<double>> solved;
    for (int attempt = 0; attempt < 6 && !solved; ++attempt) {
      const double keep = 1.0 - 0.15 * attempt;
      solved =
          kinematics.inverse(blade_pose({w.x_m, w.y_m, w.z_m}, w.yaw_rad, keep * w.pitch_rad, keep * w.roll_rad), seed);
    }
    if (!solved) {
      throw std::runtime_error("the task plan leaves the follower's reach at t = " + std::to_string(t) + " s (" +
                               phase_name(plan.phase(t)) + " phase, blade at " + std::to_string(w.x_m) + ", " +
                               std::to_string(w.y_m) + ", " + std::to_string(w.z_m) + " m, yaw " +
                               std::to_string(w.yaw_rad) + ", pitch " + std::to_string(w.pitch_rad) + ", roll " +
                               std::to_string(w.roll_rad) + " rad)");
    }
    seed = *solved;
    seed[joint(3)] = 0.0;
    seed[joint(8)] = kGripperClosed_rad;
    q.push_back(seed);
  }
  return JointTrajectory(kPlanPeriod_s, std::move(q));
}

JointTrajectory leading_motion(const TaskPlan& plan, const JointTrajectory& follower_plan,
                               const control::Gains& gains) {
  const auto samples = static_cast<std::size_t>(std::ceil(follower_plan.duration_s() / kPlanPeriod_s)) + 1;
  std::vector<PerJoint<double>> leader;
  leader.reserve(samples);
  PerJoint<double> lead{};
  // Sub-steps of a millisecond keep the integration of the first-order lead exact enough.
  constexpr int kSubsteps = 10;
  const double h = kPlanPeriod_s / kSubsteps;
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kPlanPeriod_s;
    const JointTrajectory::Sample s = follower_plan.at(t);
    PerJoint<double> q = s.q;
    for (std::size_t i = 0; i < kJointCount; ++i) {
      if (i == joint(3)) continue;  // held, not teleoperated
      q[i] += lead[i];
    }
    leader.push_back(q);
    for (int sub = 0; sub < kSubsteps; ++sub) {
      const double now = t + sub * h;
      const TaskPhase phase = plan.phase(now);
      const bool free_air = phase == TaskPhase::lift || phase == TaskPhase::transport;
      const JointTrajectory::Sample at = follower_plan.at(now);
      for (std::size_t i = 0; i < kJointCount; ++i) {
        const double drive = free_air ? at.qdd[i] : 0.0;
        lead[i] += h * (drive - gains.kp[i] * lead[i]) / gains.kd[i];
      }
    }
  }
  return JointTrajectory(kPlanPeriod_s, std::move(leader));
}

OperatorModel::OperatorModel(const JointTrajectory& motion, const BladeKinematics& kinematics,
                             const control::ControllerConfig& config)
    : period_(kPlanPeriod_s) {
  const auto samples = static_cast<std::size_t>(std::ceil(motion.duration_s() / period_)) + 1;
  samples_.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const JointTrajectory::Sample s = motion.at(static_cast<double>(k) * period_);
    const PerJoint<double> pair = kinematics.pair_inertia(s.q);
    const BladeKinematics::PairTorques id = kinematics.inverse_dynamics(s.q, s.qd, s.qdd);
    PerJoint<float> theta{}, omega{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      theta[i] = static_cast<float>(s.q[i]);
      omega[i] = static_cast<float>(s.qd[i]);
    }
    const PerJoint<float> model_l = control::model_torque(config.leader, theta, omega);
    const PerJoint<float> model_f = control::model_torque(config.follower, theta, omega);
    Expectation e{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const double jl = config.leader.inertia[i];
      const double jf = config.follower.inertia[i];
      const double j = 0.5 * (jl + jf);
      const double kf = config.gains.kf[i];
      e.feel[i] = 2.0 * j / kf + pair[i] - jl - jf;
      e.feedforward[i] = 2.0 * j * s.qdd[i] / kf + (id.leader[i] - jl * s.qdd[i] - model_l[i]) +
                         (id.follower[i] - jf * s.qdd[i] - model_f[i]);
    }
    samples_.push_back(e);
  }
}

OperatorModel::Expectation OperatorModel::at(double t_s) const {
  const double x = std::clamp(t_s / period_, 0.0, static_cast<double>(samples_.size() - 1));
  const auto k = static_cast<std::size_t>(std::floor(x));
  const std::size_t k1 = std::min(k + 1, samples_.size() - 1);
  const double f = x - static_cast<double>(k);
  Expectation e{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    e.feel[i] = samples_[k].feel[i] + f * (samples_[k1].feel[i] - samples_[k].feel[i]);
    e.feedforward[i] = samples_[k].feedforward[i] + f * (samples_[k1].feedforward[i] - samples_[k].feedforward[i]);
  }
  return e;
}

Operator::Operator(JointTrajectory motion, OperatorModel model, const HandImpedance& hand)
    : motion_(std::move(motion)), model_(std::move(model)), hand_(hand) {}

PerJoint<double> Operator::torque(double t_s, const PerJoint<double>& q, const PerJoint<double>& qd) {
  const JointTrajectory::Sample ref = motion_.at(t_s);
  const OperatorModel::Expectation expect = model_.at(t_s);
  const double dt = std::max(0.0, t_s - last_t_s_);
  last_t_s_ = t_s;
  const double w = hand_.natural_frequency_rad_s;
  PerJoint<double> tau{};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    // A hand holds even the lightest joint with some stiffness of its own: the wrist that
    // presses the turner onto the tray does not yield like the wrist's small inertia alone
    // would suggest.
    const double stiffness = std::max(expect.feel[i] * w * w, hand_.minimum_stiffness_Nm_rad);
    const double damping = 2.0 * hand_.damping_ratio * std::sqrt(stiffness * expect.feel[i]);
    const double error = ref.q[i] - q[i];
    integral_[i] += error * dt;
    tau[i] = stiffness * (error + integral_[i] / hand_.correction_time_s) + damping * (ref.qd[i] - qd[i]) +
             expect.feedforward[i];
  }
  return tau;
}

}  // namespace turner::sil

// The SIL world end to end: one demonstration from the paper's set, judged by the cameras and
// the θ2 torque, checked against what only the simulation knows; and the inputs it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "../support/held_arms.hpp"
#include "turner/dataset/episode_file.hpp"
#include "turner/sil/demonstration.hpp"
#include "turner/sil/demonstration_set.hpp"
#include "turner/sil/operator.hpp"
#include "turner/sil/scene.hpp"
#include "turner/sil/task_plan.hpp"
#include "turner/sil/world.hpp"

#include <mujoco/mujoco.h>

namespace {

namespace fs = std::filesystem;
using namespace turner::sil;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

DemonstrationCondition condition(GridPosition where, double T, double mass_kg, int trial) {
  for (const DemonstrationCondition& c : paper_demonstration_set()) {
    if (c.position == where && c.commanded_T_s == T && c.object.mass_kg == mass_kg && c.trial == trial) return c;
  }
  throw std::logic_error("no such condition in the paper's set");
}

TEST(SilScene, RefusesObjectsOffThePlateAndUnknownObjects) {
  World world(default_object(ObjectKind::pancake));
  const turner::PerJoint<double> rest{};
  EXPECT_THROW(world.reset(rest, rest, {0.45, 0.14}, 0.0), std::invalid_argument);  // over the rim
  EXPECT_THROW(world.reset(rest, rest, {1.0, 0.0}, 0.0), std::invalid_argument);
  try {
    (void)parse_object("crepe");
    ADD_FAILURE() << "an unknown object was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pancake"), std::string::npos) << "the message lists the known objects";
  }
  EXPECT_THROW((void)object_spec(ObjectKind::pancake, 0.0), std::invalid_argument);
  EXPECT_FALSE(parse_position("middle").has_value());
  EXPECT_EQ(parse_position("upper_left"), GridPosition::upper_left);
}

TEST(SilScene, ThePlanRefusesCompletionTimesItCannotMeet) {
  OperatorStyle style{};
  style.put_time_s = 1.0;
  EXPECT_THROW(TaskPlan(grid_position(GridPosition::center), style), std::invalid_argument);
  style.put_time_s = 30.0;
  EXPECT_THROW(TaskPlan(grid_position(GridPosition::center), style), std::invalid_argument);
  style.put_time_s = 8.0;
  EXPECT_THROW(TaskPlan(PlanarPosition{0.0, 0.0}, style), std::invalid_argument);
  const TaskPlan plan(grid_position(GridPosition::center), style);
  EXPECT_EQ(plan.phase(plan.put_time_s() + 0.01), TaskPhase::put);
}

TEST(SilScene, TheDemonstrationSetIsThePapers) {
  const auto set = paper_demonstration_set();
  ASSERT_EQ(set.size(), 48u);
  int train = 0;
  for (const auto& c : set) train += c.split == turner::dataset::Split::train ? 1 : 0;
  EXPECT_EQ(train, 24);
  // Seeds depend on the id alone.
  EXPECT_EQ(episode_seed(1, episode_id(set[5])), episode_seed(1, episode_id(set[5])));
  EXPECT_NE(episode_seed(1, episode_id(set[5])), episode_seed(1, episode_id(set[6])));
  EXPECT_NE(episode_seed(1, episode_id(set[5])), episode_seed(2, episode_id(set[5])));
}

TEST(SilDemonstration, SucceedsAndItsMeasurementsAgreeWithTheSimulation) {
  const DemonstrationCondition c = condition(GridPosition::upper_left, 8.0, 0.03, 1);
  const DemonstrationSpec spec = to_spec(c, 1);
  const fs::path dir = fs::temp_directory_path() / "turner_sil_trial_test";
  fs::remove_all(dir);
  fs::create_directories(dir);

  turner::dataset::Episode e;
  {
    SilSession session(c.object);
    EXPECT_LT(session.calibration().rms_residual_m(), 0.5e-3);
    DemonstrationOutcome out = session.demonstrate(spec);
    // The device stayed in TELEOP throughout.
    EXPECT_EQ(out.final_mode, turner::wire::Mode::teleop) << turner::wire::safe_reason_text(out.safe_reason);
    EXPECT_EQ(out.object_end, "tray");
    e = std::move(out.episode);
    write_episode(e, dir / "a.h5");
  }
  ASSERT_TRUE(e.truth.has_value());
  // The cameras' judgement agrees with the object's state in the simulation.
  EXPECT_TRUE(e.success);
  EXPECT_TRUE(e.truth->object_on_tray);
  // The plate camera finds the object where it really was.
  EXPECT_NEAR(e.command.x_m, e.truth->x_m, 2e-3);
  EXPECT_NEAR(e.command.y_m, e.truth->y_m, 2e-3);
  // t_f is found, near the commanded T (the operator's own error is a few tenths of a second)
  // and within 20 ms of the moment the object meets the tray.
  ASSERT_GT(e.measured_completion_time_s, 0.0);
  EXPECT_NEAR(e.measured_completion_time_s, 8.0, 1.0);
  ASSERT_GT(e.truth->object_tray_contact_s, 0.0);
  EXPECT_NEAR(e.measured_completion_time_s, e.truth->object_tray_contact_s, 0.020);
  // The turner meets the tray as well, together with the object in this put.
  ASSERT_GT(e.truth->turner_tray_contact_s, 0.0);
  EXPECT_NEAR(e.measured_completion_time_s, e.truth->turner_tray_contact_s, 0.020);
  EXPECT_EQ(e.leader.size(), e.follower.size());
  EXPECT_GT(static_cast<double>(e.leader.size()) / e.rate_hz, 9.0);
  EXPECT_EQ(e.start_image.width, 640);
  EXPECT_EQ(e.end_image.height, 480);

  // The same seed in a fresh session gives the same file, byte for byte.
  {
    SilSession session(c.object);
    write_episode(session.demonstrate(spec).episode, dir / "b.h5");
  }
  EXPECT_EQ(contents(dir / "a.h5"), contents(dir / "b.h5"));
  fs::remove_all(dir);
}

TEST(SilDemonstration, AnOperatorWhoNeverMovesFailsAndNoCompletionTimeIsFound) {
  const DemonstrationCondition c = condition(GridPosition::lower_right, 4.0, 0.09, 1);
  DemonstrationSpec spec = to_spec(c, 1);
  SilSession session(c.object);
  // Planned for real, then held at its start pose for 4 s.
  OperatorStyle style{};
  style.put_time_s = 4.0;
  const JointTrajectory planned = plan_joint_motion(TaskPlan(spec.position, style), session.kinematics(), 1.0);
  const JointTrajectory still(0.01, std::vector<turner::PerJoint<double>>(400, planned.start()));
  spec.replay = &still;
  const DemonstrationOutcome out = session.demonstrate(spec);
  EXPECT_EQ(out.final_mode, turner::wire::Mode::teleop);
  const turner::dataset::Episode& e = out.episode;
  EXPECT_FALSE(e.success);
  ASSERT_TRUE(e.truth.has_value());
  EXPECT_FALSE(e.truth->object_on_tray);
  EXPECT_LT(e.truth->object_tray_contact_s, 0.0);
  EXPECT_LT(e.truth->turner_tray_contact_s, 0.0);
  EXPECT_LT(e.measured_completion_time_s, 0.0);
}

// The operator swings the leader's base joint through 1.2 rad in 0.2 s (9.4 rad/s at the
// middle, twice the XM430's 4.8 rad/s no-load speed) a second into the demonstration: the
// device's TELEOP logic puts it in SAFE at the velocity limit, and the episode — the device's
// TELEOP telemetry — stops there and is a failure.
TEST(SilDemonstration, AnOperatorWhoSpinsAJointPastItsVelocityLimitPutsTheDeviceInSafeAndFails) {
  const DemonstrationCondition c = condition(GridPosition::upper_left, 8.0, 0.03, 1);
  DemonstrationSpec spec = to_spec(c, 1);
  SilSession session(c.object, false);
  OperatorStyle style{};
  style.put_time_s = 8.0;
  const JointTrajectory planned = plan_joint_motion(TaskPlan(spec.position, style), session.kinematics(), 1.0);
  constexpr double kStep_s = 0.01;
  constexpr double kSwingStart_s = 1.0, kSwing_s = 0.2, kSwing_rad = 1.2;
  std::vector<turner::PerJoint<double>> path(300, planned.start());
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double u = std::clamp((static_cast<double>(k) * kStep_s - kSwingStart_s) / kSwing_s, 0.0, 1.0);
    path[k][turner::joint(1)] += kSwing_rad * (1.0 - std::cos(std::numbers::pi * u)) / 2.0;
  }
  const JointTrajectory swing(kStep_s, std::move(path));
  spec.replay = &swing;
  const DemonstrationOutcome out = session.demonstrate(spec);
  EXPECT_EQ(out.final_mode, turner::wire::Mode::safe);
  EXPECT_EQ(out.safe_reason, turner::wire::SafeReason::joint_limit) << turner::wire::safe_reason_text(out.safe_reason);
  const turner::dataset::Episode& e = out.episode;
  EXPECT_FALSE(e.success);
  // Recorded until the device left TELEOP, in the swing: not the 3.6 s the path and the
  // settling take.
  const double recorded_s = static_cast<double>(e.follower.size()) / e.rate_hz;
  EXPECT_GT(recorded_s, kSwingStart_s);
  EXPECT_LT(recorded_s, kSwingStart_s + kSwing_s);
  ASSERT_EQ(e.leader.size(), e.follower.size());
  // The last sample streamed in TELEOP was still within the limit, and fast.
  const float last_omega = std::abs(e.leader.back().omega[turner::joint(1)]);
  EXPECT_GT(last_omega, 3.0f);
  EXPECT_LE(last_omega, session.controller_config().limits.velocity_rad_s[turner::joint(1)]);
}

// The object left where a fast put can leave it: its pose set, then let settle with the arms
// held out of the tray camera's view.
bool settle_and_judge(SilSession& session, double x, double y, double z, double tilt_about_x_rad, bool& resting) {
  World& world = session.world();
  const turner::PerJoint<double> away{0.0, -0.2, 0.0, -2.1, 0.0, -0.7, 0.0, kGripperClosed_rad};
  world.reset(away, away, grid_position(GridPosition::center), 0.0);
  mjModel* m = world.model();
  mjData* d = world.data();
  double* q = d->qpos + m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "object")];
  q[0] = x, q[1] = y, q[2] = z;
  q[3] = std::cos(tilt_about_x_rad / 2), q[4] = std::sin(tilt_about_x_rad / 2), q[5] = 0.0, q[6] = 0.0;
  turner::testing::step_with_arms_held(world, away, 2.0);
  resting = world.object_rests_on_tray();
  turner::vision::Image image;
  return session.judge_tray(image);
}

TEST(SilJudge, APancakeProppedBetweenTheTrayAndThePlatesRimIsNotPutOneInTheTrayIs) {
  SilSession session(object_spec(ObjectKind::pancake, 0.030));
  bool resting = false;
  // Lying in the tray, well inside its lip.
  EXPECT_TRUE(settle_and_judge(session, Tray::kCenterX_m, Tray::kCenterY_m, Tray::kSurfaceZ_m + 0.01, 0.0, resting));
  EXPECT_TRUE(resting);
  // Its near edge on the tray's floor, its far edge up on the hot plate's rim across the gap
  // (where fast puts leave it): most of it is over the tray, tilted 14°, but not put.
  EXPECT_FALSE(settle_and_judge(session, 0.44, -0.19, 0.085, -0.24, resting));
  EXPECT_FALSE(resting);
}

}  // namespace

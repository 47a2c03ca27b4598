// Autonomous trials through the firmware application on the SIL world: the device runs the
// flashed model for the whole trial, a trial is repeatable and independent of the trials
// before it, and a model commanding beyond the joint limits is stopped by SAFE mode.
#include <gtest/gtest.h>

#include "../support/holding_model.hpp"
#include "turner/nn_host/float_export.hpp"
#include "turner/nn_host/quantiser.hpp"
#include "turner/sil/autonomous_trial.hpp"

namespace turner {
namespace {

using testing::kSilHome;
using testing::ranges_around;

std::vector<std::uint8_t> int8_model(const nn_host::MinMax& m, std::uint64_t seed) {
  return testing::holding_int8_model(m, seed, "trial-test");
}

sil::AutonomousSpec spec(double T, double x = 0.5) {
  sil::AutonomousSpec s;
  s.id = "test";
  s.position = {x, 0.0};
  s.commanded_T_s = T;
  return s;
}

TEST(AutonomousTrial, RunsTheFlashedModelForTheWholeTrialAndRepeatsExactly) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), true);
  sil::AutonomousDevice device(session, sil::InferencePath::fixed_point);
  const std::vector<std::uint8_t> blob = int8_model(ranges_around(kSilHome, 0.02f), 3);
  const wire::ModelIdentity id = device.flash(blob);
  EXPECT_TRUE(id.present && id.confirmed);
  EXPECT_EQ(id.layers, 2);
  EXPECT_EQ(id.units, 16);

  const sil::AutonomousOutcome first = device.run(spec(4.0));
  EXPECT_EQ(first.final_mode, wire::Mode::autonomous);
  EXPECT_EQ(first.episode.follower.size(), static_cast<std::size_t>(std::ceil((4.0 + sil::kAfterPut_s) / 0.002)));
  EXPECT_EQ(first.episode.source, dataset::EpisodeSource::autonomous);
  // The model holds the arm near its start: the object stays on the plate, no press is seen.
  EXPECT_FALSE(first.episode.success);
  EXPECT_LT(first.episode.measured_completion_time_s, 0.0);
  EXPECT_NEAR(first.episode.command.x_m, 0.5, 0.002) << "(x, y) from the start image";
  // The leader of an autonomous episode is the model's command: it moves off the start.
  EXPECT_NE(first.episode.leader.back().theta, first.episode.leader.front().theta);

  // Another trial in between, then the first again: the same samples, bit for bit.
  device.run(spec(6.0, 0.45));
  const sil::AutonomousOutcome again = device.run(spec(4.0));
  ASSERT_EQ(again.episode.follower.size(), first.episode.follower.size());
  for (std::size_t k = 0; k < first.episode.follower.size(); ++k) {
    ASSERT_EQ(again.episode.follower[k].theta, first.episode.follower[k].theta) << "sample " << k;
  }

  // A device of its own (another worker thread) gives the same trial.
  sil::SilSession other(sil::object_spec(sil::ObjectKind::pancake, 0.03), true);
  sil::AutonomousDevice fresh(other, sil::InferencePath::fixed_point);
  fresh.flash(blob);
  const sil::AutonomousOutcome elsewhere = fresh.run(spec(4.0));
  ASSERT_EQ(elsewhere.episode.follower.size(), first.episode.follower.size());
  EXPECT_EQ(elsewhere.episode.follower.back().theta, first.episode.follower.back().theta);
}

TEST(AutonomousTrial, AModelCommandingBeyondTheJointLimitsIsStoppedBySafeMode) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), false);
  sil::AutonomousDevice device(session, sil::InferencePath::fixed_point);
  std::array<float, 7> beyond = kSilHome;
  beyond[0] = 4.0f;  // θ1 far past its limit
  device.flash(int8_model(ranges_around(beyond, 0.02f), 5));
  const sil::AutonomousOutcome out = device.run(spec(5.0));
  EXPECT_EQ(out.final_mode, wire::Mode::safe);
  EXPECT_EQ(out.safe_reason, wire::SafeReason::model_output);
  EXPECT_LT(out.episode.follower.size(), 100u) << "stopped at the first prediction";
  EXPECT_FALSE(out.episode.success);
}

TEST(AutonomousTrial, RefusesABlobTheDeviceEngineCannotRun) {
  sil::SilSession session(sil::object_spec(sil::ObjectKind::pancake, 0.03), false);
  sil::AutonomousDevice device(session, sil::InferencePath::fixed_point);
  const nn_host::Parameters<float> p = nn_host::test_models::parameters(2, 16, 1);
  nn_host::Sequence s;
  s.inputs.assign(4 * nn::kInputs, 0.5f);
  s.targets.assign(4 * nn::kOutputs, 0.0f);
  // A float blob is not the device engine's scheme: refused at commit, not run.
  const std::vector<std::uint8_t> floating = nn_host::export_float_blob(
      p, ranges_around(kSilHome, 0.02f), {1, 1, 1, 0.01f, "x"}, nn_host::test_models::first_inputs(s, 4));
  EXPECT_THROW(device.flash(floating), std::runtime_error);
}

}  // namespace
}  // namespace turner

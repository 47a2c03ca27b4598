// Episodes → 50 Hz sequences with every phase offset, and the refusal of bad episodes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "turner/nn/s2sm_io.hpp"
#include "turner/nn_host/episode_sequences.hpp"
#include "turner/nn_host/training_data.hpp"

namespace {

using namespace turner;
using nn_host::Sequence;

// θ of joint i (0-based) at sample n is n + i/10 on the follower, −n − i/10 on the leader;
// θ̇ and τ carry the sample number too, so every value says where it came from.
dataset::Episode counting_episode(std::size_t samples, const char* id = "counting") {
  dataset::Episode e;
  e.id = id;
  e.command = {0.1, -0.2, 4.0};
  for (std::size_t n = 0; n < samples; ++n) {
    control::ArmResponse f{}, l{};
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const auto v = static_cast<float>(n) + 0.1f * static_cast<float>(i);
      f.theta[i] = v;
      f.omega[i] = 1000.0f + v;
      f.tau[i] = 2000.0f + v;
      l.theta[i] = -v;
      l.omega[i] = -1000.0f - v;
      l.tau[i] = -2000.0f - v;
    }
    e.follower.push_back(f);
    e.leader.push_back(l);
  }
  return e;
}

TEST(EpisodeSequences, TenPhaseOffsetsOfNextStepPairs) {
  const std::vector<Sequence> s = nn_host::to_sequences(counting_episode(95));
  ASSERT_EQ(s.size(), 10u);
  for (std::size_t p = 0; p < 10; ++p) {
    EXPECT_EQ(s[p].phase, p);
    EXPECT_EQ(s[p].steps() + 1, (95 - p + 9) / 10) << "phase " << p;
  }
  const Sequence& q = s[3];
  for (std::size_t k = 0; k < q.steps(); ++k) {
    const auto now = static_cast<float>(3 + 10 * k);
    // θ1 of the follower now; θ4 is the third learned joint.
    EXPECT_FLOAT_EQ(q.input(k)[0], now);
    EXPECT_FLOAT_EQ(q.input(k)[2], now + 0.3f);
    EXPECT_FLOAT_EQ(q.input(k)[nn::kLearnedJointCount], 1000.0f + now);
    EXPECT_FLOAT_EQ(q.input(k)[2 * nn::kLearnedJointCount + 6], 2000.0f + now + 0.7f);
    EXPECT_FLOAT_EQ(q.input(k)[21], 0.1f);
    EXPECT_FLOAT_EQ(q.input(k)[22], -0.2f);
    EXPECT_FLOAT_EQ(q.input(k)[23], 4.0f);
    // Targets: follower then leader, 20 ms later.
    EXPECT_FLOAT_EQ(q.target(k)[0], now + 10.0f);
    EXPECT_FLOAT_EQ(q.target(k)[nn::kResponseValues], -(now + 10.0f));
    EXPECT_FLOAT_EQ(q.target(k)[nn::kResponseValues + 1], -(now + 10.0f + 0.1f));
  }
}

TEST(EpisodeSequences, Theta3IsNotLearned) {
  const std::vector<Sequence> s = nn_host::to_sequences(counting_episode(30));
  for (const float v : s[0].inputs) {
    EXPECT_GT(std::abs(v - std::round(v) - 0.2f), 1e-4f) << "theta3's value " << v << " reached the model input";
  }
}

std::string refusal(const std::vector<dataset::Episode>& episodes) {
  try {
    nn_host::to_sequences(episodes, "training");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

void expect_refusal(const std::vector<dataset::Episode>& episodes, const std::string& part) {
  const std::string message = refusal(episodes);
  EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(EpisodeSequences, EmptySetIsRefused) { expect_refusal({}, "the training set has no episodes"); }

TEST(EpisodeSequences, InconsistentEpisodesAreRefusedByName) {
  dataset::Episode lengths = counting_episode(40, "short-leader");
  lengths.leader.pop_back();
  expect_refusal({counting_episode(40), lengths},
                 "episode 'short-leader': the leader has 39 samples and the follower 40");

  dataset::Episode nan = counting_episode(40, "nan-torque");
  nan.follower[7].tau[4] = std::numeric_limits<float>::quiet_NaN();
  expect_refusal({nan}, "episode 'nan-torque': follower tau of joint 5 at sample 7 is not finite");

  dataset::Episode rate = counting_episode(40, "odd-rate");
  rate.rate_hz = 333.0;
  expect_refusal({rate}, "episode 'odd-rate': its sample rate 333 Hz is not a whole multiple");

  expect_refusal({counting_episode(15, "tiny")}, "episode 'tiny': has 15 samples");

  dataset::Episode no_time = counting_episode(40, "no-time");
  no_time.command.completion_time_s = 0.0;
  expect_refusal({no_time}, "episode 'no-time': its commanded completion time");

  expect_refusal({counting_episode(40, "twice"), counting_episode(40, "twice")}, "episode 'twice': appears twice");
}

TEST(TrainingData, ValidationSetMustNotBeEmpty) {
  nn_host::DemonstrationSplit split;
  split.training.push_back(counting_episode(40));
  try {
    nn_host::prepare(split);
    ADD_FAILURE() << "accepted a split without validation episodes";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("validation set has no episodes"), std::string::npos) << e.what();
  }
}

TEST(TrainingData, NormalisedToPlusMinusOneOverTraining) {
  nn_host::DemonstrationSplit split;
  split.training.push_back(counting_episode(60));
  split.validation.push_back(counting_episode(60, "other"));
  const nn_host::TrainingData d = nn_host::prepare(split);
  float lo = 1e9f, hi = -1e9f;
  for (const auto& s : d.training_normalised) {
    lo = std::min(lo, s.targets.minCoeff());
    hi = std::max(hi, s.targets.maxCoeff());
  }
  EXPECT_FLOAT_EQ(lo, -1.0f);
  EXPECT_FLOAT_EQ(hi, 1.0f);
  // The follower's input and output ranges are one range, so a fed-back prediction is a
  // normalised input.
  for (std::size_t i = 0; i < nn::kFedBackOutputs; ++i) {
    EXPECT_EQ(d.normalisation.input_min[i], d.normalisation.output_min[i]);
    EXPECT_EQ(d.normalisation.input_max[i], d.normalisation.output_max[i]);
  }
  // x, y and T never change here: their ranges are widened instead of left empty.
  EXPECT_FLOAT_EQ(d.normalisation.input_max[23] - d.normalisation.input_min[23], 2.0f);
}

}  // namespace

// The trainer: it learns, it is deterministic for a seed, and a run stopped and resumed
// from its checkpoint ends exactly where an uninterrupted run ends.
#include <gtest/gtest.h>

#include <filesystem>

#include "sine_task.hpp"
#include "turner/nn_host/checkpoint.hpp"
#include "turner/nn_host/trainer.hpp"

namespace {

using namespace turner::nn_host;

TrainConfig small_config() {
  TrainConfig c;
  c.layers = 2;
  c.units = 16;
  c.batch_size = 4;
  c.learning_rate = 1e-2;
  c.max_epochs = 100000;
  c.patience = 100000;
  c.seed = 5;
  c.threads = 2;
  return c;
}

class SineTask : public ::testing::Test {
 protected:
  const std::vector<SequenceData> training = sine::sequences(8, 60, 0.0);
  const std::vector<SequenceData> validation = sine::sequences(4, 60, 0.3);
};

TEST_F(SineTask, LossFallsAHundredfold) {
  const TrainConfig c = small_config();
  Trainer trainer(training, validation, fresh_training(c, sine::shape(c.layers, c.units), 0));
  const double initial = trainer.loss(trainer.state().parameters, training);
  for (int epoch = 0; epoch < 500; ++epoch) trainer.run_epoch();
  const double final_loss = trainer.loss(trainer.state().best, training);
  const double validation_loss = trainer.loss(trainer.state().best, validation);
  std::printf(
      "sine task, 2 x 16, S2SM feedback: training MSE %.3e -> %.3e (%.0fx) in %zu epochs, best epoch %zu; "
      "validation %.3e\n",
      initial, final_loss, initial / final_loss, trainer.state().epoch, trainer.state().best_epoch, validation_loss);
  EXPECT_LT(final_loss, initial / 100.0);
  EXPECT_LT(validation_loss, initial / 30.0);
}

TEST_F(SineTask, SameSeedSameParameters) {
  const TrainConfig c = small_config();
  const NetShape shape = sine::shape(c.layers, c.units);
  Trainer a(training, validation, fresh_training(c, shape, 0));
  Trainer b(training, validation, fresh_training(c, shape, 0));
  for (int e = 0; e < 5; ++e) {
    a.run_epoch();
    b.run_epoch();
  }
  EXPECT_TRUE(std::equal(a.state().parameters.flat().begin(), a.state().parameters.flat().end(),
                         b.state().parameters.flat().begin()));
  TrainConfig other = c;
  other.seed = 6;
  Trainer d(training, validation, fresh_training(other, shape, 0));
  d.run_epoch();
  EXPECT_FALSE(std::equal(a.state().parameters.flat().begin(), a.state().parameters.flat().end(),
                          d.state().parameters.flat().begin()));
}

TEST_F(SineTask, InputNoiseChangesTrainingNotValidationAndRepeats) {
  TrainConfig c = small_config();
  const NetShape shape = sine::shape(c.layers, c.units);
  Trainer clean(training, validation, fresh_training(c, shape, 0));
  c.input_noise = 0.2;
  Trainer noisy(training, validation, fresh_training(c, shape, 0));
  Trainer again(training, validation, fresh_training(c, shape, 0));
  // The same parameters give the same validation loss: the noise is for training only.
  EXPECT_EQ(clean.loss(clean.state().parameters, validation), noisy.loss(noisy.state().parameters, validation));
  const EpochRecord a = clean.run_epoch();
  const EpochRecord b = noisy.run_epoch();
  EXPECT_NE(a.training_loss, b.training_loss);
  EXPECT_EQ(b.training_loss, again.run_epoch().training_loss);
  // Another epoch draws other noise: the losses of the second epoch still repeat exactly.
  EXPECT_EQ(noisy.run_epoch().training_loss, again.run_epoch().training_loss);
  const auto& p = noisy.state().parameters.flat();
  EXPECT_TRUE(std::equal(p.begin(), p.end(), again.state().parameters.flat().begin()));
}

TEST_F(SineTask, PositionAndOffsetNoiseEachChangeTraining) {
  const TrainConfig c = small_config();
  const NetShape shape = sine::shape(c.layers, c.units);
  Trainer clean(training, validation, fresh_training(c, shape, 0));
  const double clean_loss = clean.run_epoch().training_loss;
  for (const int which : {0, 1}) {
    TrainConfig n = c;
    (which == 0 ? n.position_noise : n.offset_noise) = 0.3;
    Trainer a(training, validation, fresh_training(n, shape, 0));
    Trainer b(training, validation, fresh_training(n, shape, 0));
    const double loss = a.run_epoch().training_loss;
    EXPECT_NE(loss, clean_loss) << which;
    EXPECT_EQ(loss, b.run_epoch().training_loss) << which;
  }
}

TEST_F(SineTask, TheTurnAboutTheBaseIsRefusedForOtherModelsThanTheS2sm) {
  TrainConfig c = small_config();
  c.yaw_spread_rad = 0.1;
  const NetShape shape = sine::shape(c.layers, c.units);
  const MinMax m;
  EXPECT_THROW(Trainer(training, validation, fresh_training(c, shape, 0), &m), std::invalid_argument);
  EXPECT_THROW(Trainer(training, validation, fresh_training(c, shape, 0)), std::invalid_argument);
}

TEST_F(SineTask, ResumedRunEndsWhereAnUninterruptedOneEnds) {
  TrainConfig c = small_config();
  // The checkpoint keeps the noise and weighting settings, and the noise of later epochs repeats.
  c.input_noise = 0.05;
  c.position_noise = 0.1;
  c.offset_noise = 0.05;
  c.equal_sequences = true;
  const NetShape shape = sine::shape(c.layers, c.units);
  Trainer straight(training, validation, fresh_training(c, shape, 0));
  for (int e = 0; e < 6; ++e) straight.run_epoch();

  const auto path = std::filesystem::temp_directory_path() / "turner-resume-test.bin";
  {
    Trainer first(training, validation, fresh_training(c, shape, 0));
    for (int e = 0; e < 3; ++e) first.run_epoch();
    save_checkpoint(first.state(), path);
  }
  Trainer resumed(training, validation, load_checkpoint(path));
  EXPECT_EQ(resumed.state().epoch, 3u);
  EXPECT_TRUE(resumed.state().config.equal_sequences);
  for (int e = 0; e < 3; ++e) resumed.run_epoch();
  std::filesystem::remove(path);

  const auto& p = straight.state().parameters.flat();
  EXPECT_TRUE(std::equal(p.begin(), p.end(), resumed.state().parameters.flat().begin()));
  EXPECT_EQ(straight.state().best_epoch, resumed.state().best_epoch);
  EXPECT_EQ(straight.state().adam.steps, resumed.state().adam.steps);
  ASSERT_EQ(resumed.state().history.size(), 6u);
  EXPECT_EQ(straight.state().history.back().validation_loss, resumed.state().history.back().validation_loss);
}

TEST(Checkpoint, DamagedFileIsRefusedWithItsName) {
  const TrainConfig c = small_config();
  const auto path = std::filesystem::temp_directory_path() / "turner-damaged-checkpoint.bin";
  save_checkpoint(fresh_training(c, sine::shape(1, 4), 0), path);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 9);
  try {
    load_checkpoint(path);
    ADD_FAILURE() << "a truncated checkpoint was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CRC-32"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Checkpoint, ThreadCountDoesNotChangeTheResultForOneShard) {
  // One thread and one shard against two threads dealing to two shards: the sums differ
  // only in floating-point order, so the losses agree closely but need not be equal.
  const auto training = sine::sequences(8, 30, 0.0);
  TrainConfig one = small_config();
  one.threads = 1;
  TrainConfig two = small_config();
  Trainer a(training, training, fresh_training(one, sine::shape(2, 16), 0));
  Trainer b(training, training, fresh_training(two, sine::shape(2, 16), 0));
  EXPECT_NEAR(a.run_epoch().training_loss, b.run_epoch().training_loss, 1e-5);
}

}  // namespace

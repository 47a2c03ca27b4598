// The self-supervised run on a tiny protocol: every stage runs and the report is written;
// a second invocation recomputes nothing; damaged results and demonstrations are reported
// by name and not used; a folder of another format or other settings is refused.
#include <gtest/gtest.h>

#include <fstream>

#include "turner/selfsup/grid.hpp"
#include "turner/selfsup/selfsup_run.hpp"
#include "turner/selfsup/trial_log.hpp"
#include "turner/sil/demonstration_set.hpp"

namespace turner {
namespace {

namespace fs = std::filesystem;

selfsup::Protocol tiny() {
  selfsup::Protocol p = selfsup::preset("quick");
  p.positions = {sil::GridPosition::upper_left};
  p.times_s = {4.0};
  p.layers = 1;
  p.units = 16;
  p.original = {2, 2};
  p.fine_tune = {1, 1};
  p.round2_fine_tune = {1, 1};
  return p;
}

struct Captured {
  std::vector<std::string> notes, stages;
  selfsup::RunEvents events() {
    selfsup::RunEvents e;
    e.note = [this](const std::string& n) { notes.push_back(n); };
    e.stage_begin = [this](const std::string& s, std::size_t) { stages.push_back(s); };
    return e;
  }
  [[nodiscard]] bool noted(const std::string& part) const {
    for (const auto& n : notes) {
      if (n.find(part) != std::string::npos) return true;
    }
    return false;
  }
};

fs::path fresh_folder(const char* name) {
  const fs::path f = fs::temp_directory_path() / ("turner-selfsup-test-" + std::string(name));
  fs::remove_all(f);
  return f;
}

// The position offset and the turn about the base train the original model; the fine-tunings
// on the grid's own successes go without them unless asked; the other noise stays in both.
TEST(SelfsupProtocol, FineTuningsLeaveOutThePositionAugmentationByDefault) {
  selfsup::Protocol p = selfsup::preset("embedded");
  const nn_host::TrainConfig original = p.train_config(selfsup::Training::original, 2);
  EXPECT_GT(original.position_noise, 0.0);
  EXPECT_GT(original.yaw_spread_rad, 0.0);
  const nn_host::TrainConfig fine = p.train_config(selfsup::Training::fine_tune, 2);
  EXPECT_EQ(fine.position_noise, 0.0);
  EXPECT_EQ(fine.yaw_spread_rad, 0.0);
  EXPECT_EQ(fine.input_noise, original.input_noise);
  EXPECT_EQ(fine.offset_noise, original.offset_noise);
  p.fine_tune_position_augmentation = true;
  EXPECT_EQ(p.train_config(selfsup::Training::fine_tune, 2).position_noise, original.position_noise);
  EXPECT_EQ(p.train_config(selfsup::Training::fine_tune, 2).yaw_spread_rad, original.yaw_spread_rad);
}

// Round 2's fine-tuning has its own length (12 epochs in the embedded preset), the other
// fine-tunings theirs; both go without the position augmentation at the fine-tuning rate.
TEST(SelfsupProtocol, RoundTwoFineTunesForItsOwnLength) {
  const selfsup::Protocol p = selfsup::preset("embedded");
  const nn_host::TrainConfig round1 = p.train_config(selfsup::Training::fine_tune, 2);
  const nn_host::TrainConfig round2 = p.train_config(selfsup::Training::round2, 2);
  EXPECT_EQ(round1.max_epochs, 6u);
  EXPECT_EQ(round2.max_epochs, 12u);
  EXPECT_EQ(round2.patience, 6u);
  EXPECT_EQ(round2.learning_rate, round1.learning_rate);
  EXPECT_EQ(round2.position_noise, 0.0);
  EXPECT_EQ(round2.feedback_warmup_epochs, 0u);
  EXPECT_EQ(p.train_config(selfsup::Training::original, 2).max_epochs, 120u);
}

TEST(SelfsupGrid, PlacementsDependOnPatternAndAttemptOnly) {
  const selfsup::Pattern p{sil::GridPosition::center, 5.0, sil::object_spec(sil::ObjectKind::pancake, 0.09)};
  const auto a = selfsup::to_spec(selfsup::plan_trial("eval-original", p, 2), 1);
  const auto b = selfsup::to_spec(selfsup::plan_trial("eval-round2", p, 2), 1);
  const auto c = selfsup::to_spec(selfsup::plan_trial("eval-round2", p, 3), 1);
  EXPECT_EQ(a.position.x_m, b.position.x_m);
  EXPECT_EQ(a.object_yaw_rad, b.object_yaw_rad);
  EXPECT_NE(a.position.x_m, c.position.x_m);
  EXPECT_EQ(selfsup::pattern_key(p), "center-T5-90g");
  EXPECT_EQ(b.id, "eval-round2/center-T5-90g-2");
  EXPECT_LT(std::hypot(a.position.x_m - 0.5, a.position.y_m), 0.015) << "a few millimetres off the grid point";
}

TEST(SelfsupTrialLog, DamagedLinesAreReportedAndTheirTrialsRunAgain) {
  const fs::path f = fresh_folder("log");
  {
    selfsup::ResultWriter w(f / "results.jsonl");
    selfsup::TrialRecord r;
    r.id = "s/a-1";
    r.success = true;
    w.append(r);
  }
  std::ofstream(f / "results-2of2.jsonl") << "{\"id\": \"s/b-1\", \"succ\n";
  const selfsup::StageResults r = selfsup::load_results(f);
  EXPECT_EQ(r.by_id.size(), 1u);
  EXPECT_TRUE(r.by_id.at("s/a-1").success);
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_NE(r.problems[0].find("results-2of2.jsonl:1"), std::string::npos);
}

TEST(SelfsupRun, RunsEveryStageResumesWithoutRecomputingAndRefusesOtherFolders) {
  const fs::path run = fresh_folder("run");
  selfsup::RunSettings s;
  s.folder = run;
  s.protocol = tiny();
  s.threads = 2;

  // A damaged demonstration is reported by name and left out of training (one that succeeded:
  // training reads no other).
  sil::collect(sil::paper_demonstration_set(), run / "demos", s.protocol.seed, 2, nullptr, nullptr);
  std::ofstream(run / "demos" / "episodes" / "demo-upper_left-T4-90g-1.h5", std::ios::trunc) << "not hdf5";

  Captured first;
  ASSERT_TRUE(selfsup::run_selfsup(s, first.events()));
  EXPECT_TRUE(first.noted("skipped demonstration demo-upper_left-T4-90g-1"));
  for (const char* stage : {"train-original", "eval-original", "train-round1", "eval-round1", "train-round2",
                            "eval-round2", "eval-round2-float", "train-ablation1", "eval-ablation1",
                            "eval-fried_egg-before", "eval-hamburger_steak-before"}) {
    EXPECT_NE(std::find(first.stages.begin(), first.stages.end(), stage), first.stages.end()) << stage;
  }
  EXPECT_TRUE(fs::exists(run / "report" / "report.md"));
  EXPECT_TRUE(fs::exists(run / "models" / "round2" / "model-int8.tmb"));
  const auto results = selfsup::load_results(run / "trials" / "eval-round2");
  ASSERT_EQ(results.by_id.size(), 1u);
  EXPECT_EQ(results.by_id.begin()->second.end_mode.empty(), false);

  // Again: everything is there, nothing runs.
  const auto stamp = fs::last_write_time(run / "models" / "original" / "model-int8.tmb");
  Captured second;
  ASSERT_TRUE(selfsup::run_selfsup(s, second.events()));
  EXPECT_TRUE(second.stages.empty()) << second.stages.front();
  EXPECT_EQ(fs::last_write_time(run / "models" / "original" / "model-int8.tmb"), stamp);

  // Other settings, or another format version, are refused with what to do.
  selfsup::RunSettings other = s;
  other.protocol.units = 32;
  Captured c;
  EXPECT_THROW(selfsup::run_selfsup(other, c.events()), std::runtime_error);
  other = s;
  other.protocol.fine_tune_position_augmentation = true;
  EXPECT_THROW(selfsup::run_selfsup(other, c.events()), std::runtime_error);
  other = s;
  other.protocol.round2_fine_tune = {2, 1};
  try {
    selfsup::run_selfsup(other, c.events());
    FAIL() << "a run folder of another round-2 length was accepted";
  } catch (const std::runtime_error& e) {
    // The message names the setting that differs, and only that one.
    EXPECT_NE(std::string(e.what()).find("round2_fine_tune_epochs: 1 in the folder, 2 now"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("units"), std::string::npos) << e.what();
  }
  std::ofstream(run / "run.json") << R"({"format": "turner-selfsup", "format_version": 99})";
  try {
    selfsup::run_selfsup(s, c.events());
    FAIL() << "a run folder of another version was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("version 99"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace turner

// A stage split over two shards and merged gives the same results as one unsharded run.
#include <gtest/gtest.h>

#include "../wire/test_blobs.hpp"
#include "turner/selfsup/selfsup_run.hpp"
#include "turner/selfsup/trial_runner.hpp"

namespace turner {
namespace {

namespace fs = std::filesystem;

TEST(SelfsupShards, TwoShardsMergedEqualOneRun) {
  const fs::path root = fs::temp_directory_path() / "turner-selfsup-shards";
  fs::remove_all(root);
  std::vector<selfsup::PlannedTrial> trials;
  for (const auto& p : selfsup::grid({sil::GridPosition::left, sil::GridPosition::right}, {3.0, 4.0},
                                     {sil::object_spec(sil::ObjectKind::pancake, 0.03)})) {
    trials.push_back(selfsup::plan_trial("eval-x", p, 1));
  }
  // Any model the device takes will do: the comparison is of results, not of skill.
  const std::vector<std::uint8_t> model = testing::int8_model(1, 8, 7);
  auto batch = [&](const fs::path& folder, selfsup::Shard shard, int threads) {
    selfsup::TrialBatch b;
    b.run_folder = folder;
    b.stage = "eval-x";
    b.trials = trials;
    b.model = model;
    b.threads = threads;
    b.shard = shard;
    return selfsup::run_trials(b, nullptr);
  };
  const selfsup::StageResults whole = batch(root / "whole", {}, 1);
  ASSERT_EQ(whole.by_id.size(), trials.size());
  const selfsup::StageResults first = batch(root / "a", {1, 2}, 2);
  EXPECT_EQ(first.by_id.size(), 2u) << "each shard runs its share only";
  batch(root / "b", {2, 2}, 2);
  EXPECT_EQ(selfsup::merge_shard(root / "a", root / "b"), 1u);
  const selfsup::StageResults merged = selfsup::load_results(selfsup::stage_folder(root / "a", "eval-x"));
  ASSERT_EQ(merged.by_id.size(), trials.size());
  for (const auto& [id, r] : whole.by_id) {
    const selfsup::TrialRecord& m = merged.by_id.at(id);
    EXPECT_EQ(m.success, r.success) << id;
    EXPECT_EQ(m.completion_time_s, r.completion_time_s) << id;
    EXPECT_EQ(m.end_mode, r.end_mode) << id;
    EXPECT_EQ(m.object_end, r.object_end) << id;
  }
}

}  // namespace
}  // namespace turner

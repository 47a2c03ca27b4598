#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "turner/dataset/episode_file.hpp"
#include "turner/dataset/manifest.hpp"

namespace {

namespace fs = std::filesystem;
using namespace turner::dataset;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("turner_dataset_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expect_error_mentions(const std::function<void()>& f, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning '" << what << "'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

Episode sample_episode() {
  Episode e;
  e.id = "demo-upper_left-T8-30g-1";
  e.source = EpisodeSource::demonstration;
  e.object = "pancake";
  e.mass_kg = 0.03;
  e.seed = 0x123456789abcdefULL;
  e.command = {0.55, 0.05, 8.0};
  e.success = true;
  e.measured_completion_time_s = 8.234;
  for (int k = 0; k < 50; ++k) {
    turner::control::ArmResponse l{}, f{};
    for (std::size_t j = 0; j < turner::kJointCount; ++j) {
      l.theta[j] = 0.01f * static_cast<float>(k) + static_cast<float>(j);
      l.omega[j] = -0.5f * static_cast<float>(j);
      l.tau[j] = 0.125f * static_cast<float>(k % 7);
      f.theta[j] = l.theta[j] - 0.001f;
      f.omega[j] = l.omega[j] + 0.25f;
      f.tau[j] = -l.tau[j];
    }
    e.leader.push_back(l);
    e.follower.push_back(f);
  }
  e.start_image = {4, 3, std::vector<std::uint8_t>(36, 0)};
  for (std::size_t i = 0; i < 36; ++i) e.start_image.rgb[i] = static_cast<std::uint8_t>(i * 7);
  e.end_image = {4, 3, std::vector<std::uint8_t>(36, 200)};
  e.truth = Episode::Truth{0.551, 0.049, 8.21, true, 8.196};
  return e;
}

TEST(EpisodeFile, RoundTripsEveryField) {
  const fs::path dir = scratch("roundtrip");
  const Episode e = sample_episode();
  write_episode(e, dir / "e.h5");
  const Episode r = read_episode(dir / "e.h5");
  EXPECT_EQ(r.id, e.id);
  EXPECT_EQ(r.source, e.source);
  EXPECT_EQ(r.object, e.object);
  EXPECT_DOUBLE_EQ(r.mass_kg, e.mass_kg);
  EXPECT_EQ(r.seed, e.seed);
  EXPECT_DOUBLE_EQ(r.rate_hz, e.rate_hz);
  EXPECT_DOUBLE_EQ(r.command.x_m, e.command.x_m);
  EXPECT_DOUBLE_EQ(r.command.y_m, e.command.y_m);
  EXPECT_DOUBLE_EQ(r.command.completion_time_s, e.command.completion_time_s);
  EXPECT_EQ(r.success, e.success);
  EXPECT_DOUBLE_EQ(r.measured_completion_time_s, e.measured_completion_time_s);
  ASSERT_EQ(r.leader.size(), e.leader.size());
  for (std::size_t k = 0; k < e.leader.size(); ++k) {
    for (std::size_t j = 0; j < turner::kJointCount; ++j) {
      EXPECT_EQ(r.leader[k].theta[j], e.leader[k].theta[j]);
      EXPECT_EQ(r.leader[k].omega[j], e.leader[k].omega[j]);
      EXPECT_EQ(r.leader[k].tau[j], e.leader[k].tau[j]);
      EXPECT_EQ(r.follower[k].theta[j], e.follower[k].theta[j]);
      EXPECT_EQ(r.follower[k].omega[j], e.follower[k].omega[j]);
      EXPECT_EQ(r.follower[k].tau[j], e.follower[k].tau[j]);
    }
  }
  EXPECT_EQ(r.start_image.width, 4);
  EXPECT_EQ(r.start_image.height, 3);
  EXPECT_EQ(r.start_image.rgb, e.start_image.rgb);
  EXPECT_EQ(r.end_image.rgb, e.end_image.rgb);
  ASSERT_TRUE(r.truth.has_value());
  EXPECT_DOUBLE_EQ(r.truth->x_m, 0.551);
  EXPECT_DOUBLE_EQ(r.truth->object_tray_contact_s, 8.21);
  EXPECT_TRUE(r.truth->object_on_tray);
  EXPECT_DOUBLE_EQ(r.truth->turner_tray_contact_s, 8.196);
}

TEST(EpisodeFile, AFileWithoutTheTurnersContactReadsItAsNone) {
  // Episodes recorded before the turner's tray contact was kept have every other attribute.
  const fs::path dir = scratch("noturnercontact");
  write_episode(sample_episode(), dir / "e.h5");
  {
    const hid_t file = H5Fopen((dir / "e.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t truth = H5Gopen2(file, "truth", H5P_DEFAULT);
    ASSERT_GE(truth, 0);
    EXPECT_GE(H5Adelete(truth, "turner_tray_contact_s"), 0);
    H5Gclose(truth);
    H5Fclose(file);
  }
  const Episode r = read_episode(dir / "e.h5");
  ASSERT_TRUE(r.truth.has_value());
  EXPECT_DOUBLE_EQ(r.truth->object_tray_contact_s, 8.21);
  EXPECT_LT(r.truth->turner_tray_contact_s, 0.0);
}

TEST(EpisodeFile, WithoutTruthReadsWithoutTruth) {
  const fs::path dir = scratch("notruth");
  Episode e = sample_episode();
  e.truth.reset();
  e.source = EpisodeSource::autonomous;
  write_episode(e, dir / "e.h5");
  const Episode r = read_episode(dir / "e.h5");
  EXPECT_FALSE(r.truth.has_value());
  EXPECT_EQ(r.source, EpisodeSource::autonomous);
}

TEST(EpisodeFile, TheSameEpisodeGivesTheSameBytes) {
  const fs::path dir = scratch("bytes");
  write_episode(sample_episode(), dir / "a.h5");
  write_episode(sample_episode(), dir / "b.h5");
  EXPECT_EQ(contents(dir / "a.h5"), contents(dir / "b.h5"));
}

TEST(EpisodeFile, BadFilesAreNamedWithWhatIsWrong) {
  const fs::path dir = scratch("bad");
  expect_error_mentions([&] { (void)read_episode(dir / "missing.h5"); }, "no episode file");
  { std::ofstream(dir / "text.h5") << "this is not HDF5\n"; }
  expect_error_mentions([&] { (void)read_episode(dir / "text.h5"); }, "not an HDF5 file");
  write_episode(sample_episode(), dir / "whole.h5");
  const std::string bytes = contents(dir / "whole.h5");
  { std::ofstream(dir / "cut.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2); }
  expect_error_mentions([&] { (void)read_episode(dir / "cut.h5"); }, "cut.h5");
}

TEST(EpisodeFile, RefusesUnequalTracesAndAnUnwritableFolderKeepingTheOldFile) {
  const fs::path dir = scratch("refuse");
  Episode e = sample_episode();
  write_episode(e, dir / "e.h5");
  const std::string before = contents(dir / "e.h5");
  e.follower.pop_back();
  expect_error_mentions([&] { write_episode(e, dir / "e.h5"); }, "differ in length");
  EXPECT_EQ(contents(dir / "e.h5"), before);  // the good file is still there, unchanged
  expect_error_mentions([&] { write_episode(sample_episode(), dir / "no" / "such" / "e.h5"); }, "cannot write");
  // No temporary files are left behind.
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir)) files += f.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
}

ManifestEntry entry(const std::string& id, Split split) {
  ManifestEntry m;
  m.id = id;
  m.file = "episodes/" + id + ".h5";
  m.split = split;
  m.source = "demonstration";
  m.object = "pancake";
  m.mass_kg = 0.09;
  m.position = "center";
  m.command_x_m = 0.5;
  m.command_T_s = 4.0;
  m.success = true;
  m.completion_time_s = 4.1;
  return m;
}

TEST(Manifest, RoundTripsSortedAndReplacesById) {
  const fs::path dir = scratch("manifest");
  EXPECT_TRUE(Manifest::load(dir).entries().empty());  // no manifest yet is an empty one
  Manifest m;
  m.add(entry("b", Split::validation));
  m.add(entry("a", Split::train));
  ManifestEntry again = entry("b", Split::validation);
  again.success = false;
  again.round = 2;
  m.add(again);
  m.save(dir);
  const Manifest r = Manifest::load(dir);
  ASSERT_EQ(r.entries().size(), 2u);
  EXPECT_EQ(r.entries()[0].id, "a");
  EXPECT_EQ(r.entries()[1].id, "b");
  EXPECT_FALSE(r.entries()[1].success);
  EXPECT_EQ(r.entries()[1].round, 2);
  EXPECT_EQ(r.entries()[1].split, Split::validation);
  EXPECT_DOUBLE_EQ(r.entries()[0].completion_time_s, 4.1);
}

TEST(Manifest, BadManifestsAreNamed) {
  const fs::path dir = scratch("badmanifest");
  const fs::path file = dir / Manifest::kFileName;
  { std::ofstream(file) << "{ not json"; }
  expect_error_mentions([&] { (void)Manifest::load(dir); }, "not valid JSON");
  { std::ofstream(file) << R"({"format": "something-else", "format_version": 1, "episodes": []})"; }
  expect_error_mentions([&] { (void)Manifest::load(dir); }, "not a turner dataset manifest");
  { std::ofstream(file) << R"({"format": "turner-dataset", "format_version": 99, "episodes": []})"; }
  expect_error_mentions([&] { (void)Manifest::load(dir); }, "format_version 99");
  Manifest m;
  m.add(entry("a", Split::train));
  m.save(dir);
  std::string text = contents(file);
  const auto at =
      text.find("\"validation\"") != std::string::npos ? text.find("\"validation\"") : text.find("\"train\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 7, "\"tests\"");
  { std::ofstream(file) << text; }
  expect_error_mentions([&] { (void)Manifest::load(dir); }, "split must be train or validation");
}

}  // namespace

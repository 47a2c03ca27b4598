#include <gtest/gtest.h>

#include <filesystem>

#include "turner/vision/hsv_mask.hpp"
#include "turner/vision/image.hpp"
#include "turner/vision/plate_calibration.hpp"

namespace {

using namespace turner::vision;

TEST(Hsv, MatchesOpenCvScales) {
  const std::uint8_t orange[] = {165, 113, 32};
  const Hsv h = to_hsv(orange);
  EXPECT_NEAR(h.h, 18.3, 0.1);   // OpenCV's 0–180 hue
  EXPECT_NEAR(h.s, 205.5, 0.1);  // 0–255: (165 − 32) / 165 · 255
  EXPECT_NEAR(h.v, 165.0, 1e-9);
  const std::uint8_t blue[] = {0, 0, 255};
  EXPECT_NEAR(to_hsv(blue).h, 120.0, 1e-9);
}

TEST(HsvMask, ThePapersRangeKeepsPancakeAndRejectsPlateTrayAndTooBrightOrange) {
  Image img{
      4, 1, {165, 113, 32, /* pancake */ 30, 30, 32, /* plate */ 230, 232, 240, /* tray */ 220, 150, 40 /* v > 180 */}};
  const Mask m = binarise(img, HsvRange{});
  EXPECT_EQ(m.count, 1);
  EXPECT_DOUBLE_EQ(m.cx, 0.0);
}

TEST(HsvMask, RegionAndCentroid) {
  Image img{10, 10, std::vector<std::uint8_t>(300, 0)};
  for (int y = 2; y < 5; ++y) {
    for (int x = 6; x < 9; ++x) {
      std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * 10 + x) * 3];
      p[0] = 165;
      p[1] = 113;
      p[2] = 32;
    }
  }
  const Mask all = binarise(img, HsvRange{});
  EXPECT_EQ(all.count, 9);
  EXPECT_DOUBLE_EQ(all.cx, 7.0);
  EXPECT_DOUBLE_EQ(all.cy, 3.0);
  EXPECT_EQ(binarise(img, HsvRange{}, Region{0, 0, 7, 10}).count, 3);
}

TEST(PlateCalibration, RecoversAnAffineMapAndRefusesCollinearPoints) {
  std::vector<PixelPoint> px;
  std::vector<PlanePoint> pos;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double u = 100.0 + 50.0 * i;
      const double v = 80.0 + 40.0 * j;
      px.push_back({u, v});
      pos.push_back({0.5 - 0.0006 * v, 0.1 - 0.0006 * u});
    }
  }
  const PlateCalibration c = PlateCalibration::fit(px, pos);
  const PlanePoint p = c.to_plane({125.0, 90.0});
  EXPECT_NEAR(p.x, 0.5 - 0.0006 * 90.0, 1e-9);
  EXPECT_NEAR(p.y, 0.1 - 0.0006 * 125.0, 1e-9);
  EXPECT_LT(c.rms_residual_m(), 1e-9);
  EXPECT_THROW(PlateCalibration::fit({{0, 0}, {1, 1}, {2, 2}}, {{0, 0}, {1, 1}, {2, 2}}), std::invalid_argument);
}

TEST(Png, RoundTripsAndNamesAMissingFile) {
  const Image img{3, 2, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18}};
  const auto path = std::filesystem::temp_directory_path() / "turner_png_test.png";
  write_png(img, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgb, img.rgb);
  std::filesystem::remove(path);
  try {
    read_png("/nonexistent/turner.png");
    FAIL() << "a missing file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/turner.png"), std::string::npos);
  }
}

}  // namespace

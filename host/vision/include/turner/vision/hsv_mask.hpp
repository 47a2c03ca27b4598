// The paper's colour binarisation (Sec. V-B, V-C): a pixel is "white" when its hue, saturation
// and value, on OpenCV's 8-bit scales (H in 0–180, S and V in 0–255), satisfy
// 15 < h < 35.5, s > 100 and v < 180: the golden brown of a pancake, not the plate, the tray
// or the turner.
#pragma once

#include "turner/vision/image.hpp"

namespace turner::vision {

struct HsvRange {
  double hue_min = 15.0;
  double hue_max = 35.5;
  double saturation_min = 100.0;
  double value_max = 180.0;
};

struct Hsv {
  double h, s, v;  // OpenCV 8-bit scales
};
Hsv to_hsv(const std::uint8_t* rgb);

// Pixel rectangle, half-open: [x0, x1) × [y0, y1).
struct Region {
  int x0, y0, x1, y1;
};

struct Mask {
  int count = 0;    // white pixels
  double cx = 0.0;  // their centroid [px], meaningful when count > 0
  double cy = 0.0;
};

Mask binarise(const Image& image, const HsvRange& range, const Region& region);
Mask binarise(const Image& image, const HsvRange& range);

// The binarised image itself, white on black, for the run's records.
Image mask_image(const Image& image, const HsvRange& range);

}  // namespace turner::vision

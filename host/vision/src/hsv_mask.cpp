#include "turner/vision/hsv_mask.hpp"

#include <algorithm>

namespace turner::vision {

Hsv to_hsv(const std::uint8_t* rgb) {
  const double r = rgb[0];
  const double g = rgb[1];
  const double b = rgb[2];
  const double v = std::max({r, g, b});
  const double lo = std::min({r, g, b});
  const double delta = v - lo;
  const double s = v > 0.0 ? 255.0 * delta / v : 0.0;
  double h = 0.0;
  if (delta > 0.0) {
    if (v == r) {
      h = 60.0 * (g - b) / delta;
    } else if (v == g) {
      h = 120.0 + 60.0 * (b - r) / delta;
    } else {
      h = 240.0 + 60.0 * (r - g) / delta;
    }
    if (h < 0.0) h += 360.0;
  }
  return {h / 2.0, s, v};  // OpenCV halves the hue to fit 8 bits
}

namespace {

bool white(const std::uint8_t* rgb, const HsvRange& range) {
  const Hsv p = to_hsv(rgb);
  return p.h > range.hue_min && p.h < range.hue_max && p.s > range.saturation_min && p.v < range.value_max;
}

}  // namespace

Mask binarise(const Image& image, const HsvRange& range, const Region& region) {
  Mask m;
  double sx = 0.0;
  double sy = 0.0;
  const int x0 = std::max(0, region.x0);
  const int y0 = std::max(0, region.y0);
  const int x1 = std::min(image.width, region.x1);
  const int y1 = std::min(image.height, region.y1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (!white(image.pixel(x, y), range)) continue;
      ++m.count;
      sx += x;
      sy += y;
    }
  }
  if (m.count > 0) {
    m.cx = sx / m.count;
    m.cy = sy / m.count;
  }
  return m;
}

Mask binarise(const Image& image, const HsvRange& range) {
  return binarise(image, range, Region{0, 0, image.width, image.height});
}

Image mask_image(const Image& image, const HsvRange& range) {
  Image out{image.width, image.height, std::vector<std::uint8_t>(image.rgb.size(), 0)};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!white(image.pixel(x, y), range)) continue;
      std::uint8_t* p = &out.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
      p[0] = p[1] = p[2] = 255;
    }
  }
  return out;
}

}  // namespace turner::vision

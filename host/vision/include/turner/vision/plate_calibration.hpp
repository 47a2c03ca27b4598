// From a pixel of the camera above the hot plate to plate coordinates (robot frame, metres),
// as a camera is calibrated on the bench: place the object at known positions, find its
// centroid in each image, and fit the affine map that takes centroids to positions by least
// squares. Affine is exact for a camera looking straight down at a plane, and the fit absorbs
// the object's thickness (its top is what the camera sees).
#pragma once

#include <array>
#include <vector>

namespace turner::vision {

struct PixelPoint {
  double u, v;
};
struct PlanePoint {
  double x, y;
};

class PlateCalibration {
 public:
  PlateCalibration() = default;
  // Throws std::invalid_argument with fewer than three non-collinear points.
  static PlateCalibration fit(const std::vector<PixelPoint>& pixels, const std::vector<PlanePoint>& positions);

  [[nodiscard]] PlanePoint to_plane(PixelPoint p) const;
  [[nodiscard]] double rms_residual_m() const { return rms_; }
  [[nodiscard]] const std::array<double, 6>& coefficients() const { return a_; }

 private:
  std::array<double, 6> a_{};  // x = a0 + a1·u + a2·v, y = a3 + a4·u + a5·v
  double rms_ = 0.0;
};

}  // namespace turner::vision

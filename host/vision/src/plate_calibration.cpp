#include "turner/vision/plate_calibration.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace turner::vision {

PlateCalibration PlateCalibration::fit(const std::vector<PixelPoint>& pixels,
                                       const std::vector<PlanePoint>& positions) {
  if (pixels.size() != positions.size() || pixels.size() < 3) {
    throw std::invalid_argument("plate calibration needs at least three object positions with a centroid each");
  }
  const auto n = static_cast<Eigen::Index>(pixels.size());
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd bx(n), by(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    a(k, 0) = 1.0;
    a(k, 1) = pixels[i].u;
    a(k, 2) = pixels[i].v;
    bx(k) = positions[i].x;
    by(k) = positions[i].y;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 3) throw std::invalid_argument("plate calibration positions are collinear: use a grid of positions");
  const Eigen::Vector3d cx = qr.solve(bx);
  const Eigen::Vector3d cy = qr.solve(by);
  PlateCalibration c;
  c.a_ = {cx(0), cx(1), cx(2), cy(0), cy(1), cy(2)};
  c.rms_ = std::sqrt(((a * cx - bx).squaredNorm() + (a * cy - by).squaredNorm()) / static_cast<double>(n));
  return c;
}

PlanePoint PlateCalibration::to_plane(PixelPoint p) const {
  return {a_[0] + a_[1] * p.u + a_[2] * p.v, a_[3] + a_[4] * p.u + a_[5] * p.v};
}

}  // namespace turner::vision

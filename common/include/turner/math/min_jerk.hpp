// Minimum-jerk progress 10s³ − 15s⁴ + 6s⁵ over s ∈ [0, 1] (clamped outside), and its slope
// ds: from rest to rest with no jump in acceleration, the profile a person's point-to-point
// hand motion follows.
#pragma once

namespace turner::math {

constexpr double min_jerk(double s) {
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

constexpr double min_jerk_slope(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  return 30.0 * s * s * (1.0 - s) * (1.0 - s);
}

}  // namespace turner::math

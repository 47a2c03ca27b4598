#include "turner/math/scalar.hpp"

namespace turner::math {
namespace {

constexpr float kNaN = __builtin_nanf("");

// Nearest integer of a float known to be within ±2^30.
int round_to_int(float x) { return static_cast<int>(x >= 0.0f ? x + 0.5f : x - 0.5f); }

}  // namespace

float exp(float x) {
  if (!is_finite(x)) return x > 0.0f ? x : (x < 0.0f ? 0.0f : kNaN);
  if (x > 88.0f) return __builtin_inff();
  if (x < -87.0f) return 0.0f;
  // x = k ln2 + r with |r| ≤ ln2/2; ln 2 split in two so that k·ln2_hi is exact.
  constexpr float kLn2Hi = 0.693145751953125f;
  constexpr float kLn2Lo = 1.42860682030941723212e-6f;
  constexpr float kInvLn2 = 1.44269504088896340736f;
  const int k = round_to_int(x * kInvLn2);
  const float kf = static_cast<float>(k);
  const float r = (x - kf * kLn2Hi) - kf * kLn2Lo;
  float p = 1.0f / 5040.0f;
  p = p * r + 1.0f / 720.0f;
  p = p * r + 1.0f / 120.0f;
  p = p * r + 1.0f / 24.0f;
  p = p * r + 1.0f / 6.0f;
  p = p * r + 0.5f;
  p = p * r + 1.0f;
  p = p * r + 1.0f;
  // Scale by 2^k through the exponent field; k is within [-126, 127] here.
  const unsigned bits = static_cast<unsigned>(k + 127) << 23;
  return p * __builtin_bit_cast(float, bits);
}

float sin(float x) {
  if (!(abs(x) <= 1.0e5f)) return kNaN;
  // x = kπ + r with |r| ≤ π/2 (Cody–Waite: π in three parts, the first two exact in
  // products with k), then sin x = (−1)^k sin r.
  constexpr float kPiA = 3.140625f;
  constexpr float kPiB = 9.670257568359375e-4f;
  constexpr float kPiC = 6.27832936e-7f;
  constexpr float kInvPi = 0.318309886183790671538f;
  const int k = round_to_int(x * kInvPi);
  const float kf = static_cast<float>(k);
  const float r = ((x - kf * kPiA) - kf * kPiB) - kf * kPiC;
  const float r2 = r * r;
  // Taylor series to r^11: truncation error ≤ (π/2)^13 / 13! ≈ 6e-8.
  float p = -1.0f / 39916800.0f;
  p = p * r2 + 1.0f / 362880.0f;
  p = p * r2 - 1.0f / 5040.0f;
  p = p * r2 + 1.0f / 120.0f;
  p = p * r2 - 1.0f / 6.0f;
  const float s = r + r * r2 * p;
  return (k & 1) != 0 ? -s : s;
}

}  // namespace turner::math

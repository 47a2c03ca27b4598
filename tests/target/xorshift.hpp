// A 32-bit xorshift generator: the same pseudo-random input vectors on every target.
#pragma once

#include <cstdint>

namespace turner::testing {

class Xorshift32 {
 public:
  explicit Xorshift32(std::uint32_t seed) : state_(seed != 0 ? seed : 1u) {}

  std::uint32_t next() {
    state_ ^= state_ << 13;
    state_ ^= state_ >> 17;
    state_ ^= state_ << 5;
    return state_;
  }

  // Uniform in [lo, hi), from the top 24 bits so the float conversion is exact.
  float uniform(float lo, float hi) {
    const float unit = static_cast<float>(next() >> 8) * (1.0f / 16777216.0f);
    return lo + (hi - lo) * unit;
  }

 private:
  std::uint32_t state_;
};

}  // namespace turner::testing

// Joint indexing shared by every layer: the paper numbers the CRANE-X7's joints θ1…θ7 and
// the gripper θ8 (Sec. III-A); arrays here are 0-based, so θ_n lives at index n − 1.
#pragma once

#include <array>
#include <cstddef>

namespace turner {

inline constexpr std::size_t kJointCount = 8;

template <typename T>
using PerJoint = std::array<T, kJointCount>;

// Index of θ_n (1-based paper numbering) in a PerJoint array.
constexpr std::size_t joint(std::size_t paper_number) { return paper_number - 1; }

}  // namespace turner

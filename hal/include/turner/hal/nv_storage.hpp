// Non-volatile storage with the rules of NOR flash: erased bytes read 0xFF, erasing works on
// whole sectors, programming can only clear bits (1 → 0), at offsets aligned to 4 bytes.
// Reads are memory-mapped, so that a model blob is used in place. Calls never block longer
// than the one operation and say whether it was done; a write that breaks the rules is
// refused, not half done.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::hal {

inline constexpr std::size_t kProgramAlignment = 4;

template <typename T>
concept NvStorage = requires(T storage, const T view, std::size_t n, std::span<const std::uint8_t> bytes) {
  { view.sector_bytes() } -> std::same_as<std::size_t>;
  { view.bytes() } -> std::same_as<std::span<const std::uint8_t>>;
  // Sets sector n to 0xFF.
  { storage.erase_sector(n) } -> std::same_as<bool>;
  // Programs bytes at offset n; false when out of range, misaligned or a bit would be set.
  { storage.program(n, bytes) } -> std::same_as<bool>;
};

}  // namespace turner::hal

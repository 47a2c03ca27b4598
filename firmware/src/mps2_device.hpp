// What the MPS2 device images share: the weight slots in RAM with flash rules (the boards'
// code memory has no flash controller) and the kind of core they report to the host.
#pragma once

#include <cstddef>
#include <cstdint>

#include "turner/firmware/weight_slots.hpp"
#include "turner/hal/ram_flash.hpp"
#include "turner/wire/messages.hpp"

namespace turner::mps2 {

inline constexpr std::size_t kSlotBytes = 256 * 1024;
inline constexpr std::size_t kSectorBytes = 4096;
#if defined(TURNER_CORTEX_M7)
inline constexpr wire::DeviceKind kKind = wire::DeviceKind::cortex_m7;
#else
inline constexpr wire::DeviceKind kKind = wire::DeviceKind::cortex_m4f;
#endif

// The slots, erased as a new part's flash would be.
inline hal::RamFlash& erased_slots() {
  alignas(8) static std::uint8_t memory[firmware::kSlotCount * kSlotBytes];
  static hal::RamFlash flash(memory, kSectorBytes);
  for (std::size_t s = 0; s < sizeof memory / kSectorBytes; ++s) flash.erase_sector(s);
  return flash;
}

}  // namespace turner::mps2

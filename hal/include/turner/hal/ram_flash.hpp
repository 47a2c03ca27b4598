// NvStorage over plain memory, enforcing the flash rules of nv_storage.hpp: the weight slots
// of the SIL device and of QEMU's boards (which have no flash controller to program), and
// the storage the power-loss tests cut off.
#pragma once

#include <cstring>

#include "turner/hal/nv_storage.hpp"

namespace turner::hal {

class RamFlash {
 public:
  // memory.size() must be a multiple of sector_bytes.
  RamFlash(std::span<std::uint8_t> memory, std::size_t sector_bytes) : memory_(memory), sector_bytes_(sector_bytes) {}

  [[nodiscard]] std::size_t sector_bytes() const { return sector_bytes_; }
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return memory_; }

  bool erase_sector(std::size_t sector) {
    if (sector >= memory_.size() / sector_bytes_) return false;
    std::memset(memory_.data() + sector * sector_bytes_, 0xFF, sector_bytes_);
    return true;
  }

  bool program(std::size_t offset, std::span<const std::uint8_t> data) {
    if (offset % kProgramAlignment != 0 || offset > memory_.size() || data.size() > memory_.size() - offset) {
      return false;
    }
    for (std::size_t i = 0; i < data.size(); ++i) {
      if ((memory_[offset + i] & data[i]) != data[i]) return false;
    }
    std::memcpy(memory_.data() + offset, data.data(), data.size());
    return true;
  }

 private:
  std::span<std::uint8_t> memory_;
  std::size_t sector_bytes_;
};

static_assert(NvStorage<RamFlash>);

}  // namespace turner::hal

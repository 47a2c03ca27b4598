// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial and final value 0xFFFFFFFF):
// the checksum of model blobs, wire frames and on-target result digests. "123456789" → 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::codec {

class Crc32 {
 public:
  void update(std::span<const std::uint8_t> bytes);
  void update_u32(std::uint32_t word);  // little-endian bytes of word
  [[nodiscard]] std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace turner::codec

#include "turner/wire/serial_frame.hpp"

#include "turner/codec/crc32.hpp"
#include "turner/wire/byte_io.hpp"

namespace turner::wire {

std::optional<std::size_t> encode_serial_frame(std::span<const std::uint8_t> packet, std::span<std::uint8_t> out) {
  if (out.size() < serial_frame_max_bytes(packet.size())) return std::nullopt;
  std::uint8_t crc[kFrameCrcBytes];
  ByteWriter(crc).u32(codec::crc32(packet));
  CobsWriter w(out.first(out.size() - 1));
  w.put(packet);
  w.put(crc);
  const std::optional<std::size_t> n = w.finish();
  if (!n) return std::nullopt;
  out[*n] = 0;
  return *n + 1;
}

SerialFrameDecoder::Result SerialFrameDecoder::push(std::uint8_t byte) {
  if (byte != 0) {
    if (size_ < buffer_.size()) {
      buffer_[size_++] = byte;
    } else {
      overflowed_ = true;
    }
    return {};
  }
  const std::size_t size = size_;
  const bool overflowed = overflowed_;
  size_ = 0;
  overflowed_ = false;
  if (size == 0 && !overflowed) return {};  // back-to-back delimiters: idle line
  if (overflowed) {
    ++counters_.too_long;
    return {FrameError::too_long, {}};
  }
  const std::optional<std::size_t> n = cobs_decode(buffer_.first(size), buffer_);
  if (!n) {
    ++counters_.bad_stuffing;
    return {FrameError::bad_stuffing, {}};
  }
  if (*n < kFrameCrcBytes + 1) {
    ++counters_.too_short;
    return {FrameError::too_short, {}};
  }
  const std::span<const std::uint8_t> packet = buffer_.first(*n - kFrameCrcBytes);
  ByteReader crc(buffer_.subspan(*n - kFrameCrcBytes, kFrameCrcBytes));
  if (crc.u32() != codec::crc32(packet)) {
    ++counters_.bad_crc;
    return {FrameError::bad_crc, {}};
  }
  ++counters_.frames;
  return {FrameError::none, packet};
}

}  // namespace turner::wire

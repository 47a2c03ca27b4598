// Little-endian field writing and reading over a byte span, for wire messages: a write past
// the end or a read past the end is remembered (ok() turns false) instead of trapping, so a
// message is built or parsed straight through and checked once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace turner::wire {

class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> out) : out_(out) {}

  ByteWriter& u8(std::uint8_t v) { return bytes({&v, 1}); }
  ByteWriter& u16(std::uint16_t v) {
    const std::uint8_t b[2] = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8)};
    return bytes(b);
  }
  ByteWriter& u32(std::uint32_t v) {
    const std::uint8_t b[4] = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8),
                               static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
    return bytes(b);
  }
  ByteWriter& i16(std::int16_t v) { return u16(static_cast<std::uint16_t>(v)); }
  ByteWriter& f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return u32(bits);
  }
  ByteWriter& bytes(std::span<const std::uint8_t> b) {
    if (!ok_ || b.size() > out_.size() - size_) {
      ok_ = false;
      return *this;
    }
    if (!b.empty()) std::memcpy(out_.data() + size_, b.data(), b.size());
    size_ += b.size();
    return *this;
  }

  [[nodiscard]] bool ok() const { return ok_; }
  [[nodiscard]] std::size_t size() const { return size_; }
  [[nodiscard]] std::span<const std::uint8_t> written() const { return out_.first(size_); }

 private:
  std::span<std::uint8_t> out_;
  std::size_t size_ = 0;
  bool ok_ = true;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() {
    const std::span<const std::uint8_t> b = take(1);
    return b.empty() ? 0 : b[0];
  }
  std::uint16_t u16() {
    const std::span<const std::uint8_t> b = take(2);
    return b.empty() ? 0 : static_cast<std::uint16_t>(b[0] | (b[1] << 8));
  }
  std::uint32_t u32() {
    const std::span<const std::uint8_t> b = take(4);
    if (b.empty()) return 0;
    return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
           (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  float f32() {
    const std::uint32_t bits = u32();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::span<const std::uint8_t> take(std::size_t n) {
    if (!ok_ || n > in_.size() - at_) {
      ok_ = false;
      return {};
    }
    const std::span<const std::uint8_t> b = in_.subspan(at_, n);
    at_ += n;
    return b;
  }
  std::span<const std::uint8_t> rest() { return take(in_.size() - at_); }

  [[nodiscard]] bool ok() const { return ok_; }
  // Every byte read and none missing: what a fixed-size message must satisfy.
  [[nodiscard]] bool exhausted() const { return ok_ && at_ == in_.size(); }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace turner::wire

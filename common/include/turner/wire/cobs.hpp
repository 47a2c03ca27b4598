// Consistent Overhead Byte Stuffing: removes every zero byte from a frame at a cost of one
// byte per 254 (plus one), so that a single zero can delimit frames on a byte stream and a
// receiver that joins mid-stream resynchronises at the next zero.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace turner::wire {

constexpr std::size_t cobs_max_encoded(std::size_t n) { return n + n / 254 + 1; }

// Encodes byte by byte, so that a frame can be stuffed from several pieces without first
// copying them together. out must hold cobs_max_encoded(bytes put), or ok() turns false.
class CobsWriter {
 public:
  explicit CobsWriter(std::span<std::uint8_t> out) : out_(out), ok_(!out.empty()) {}

  void put(std::uint8_t byte);
  void put(std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t b : bytes) put(b);
  }
  // Closes the last block; the encoded length, or nothing when out was too small.
  std::optional<std::size_t> finish();

 private:
  void close_block();

  std::span<std::uint8_t> out_;
  std::size_t code_at_ = 0;
  std::size_t at_ = 1;
  std::uint8_t code_ = 1;
  bool ok_;
};

// The encoded length, or nothing when out is smaller than cobs_max_encoded(in.size()).
std::optional<std::size_t> cobs_encode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out);

// Decodes in place-safe (out may be in): the decoded length, or nothing when the input
// holds a zero or a code that points past its end.
std::optional<std::size_t> cobs_decode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out);

}  // namespace turner::wire

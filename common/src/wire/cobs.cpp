#include "turner/wire/cobs.hpp"

namespace turner::wire {

void CobsWriter::close_block() {
  out_[code_at_] = code_;
  code_at_ = at_++;
  code_ = 1;
}

void CobsWriter::put(std::uint8_t byte) {
  if (!ok_) return;
  // A block may need one more byte (its next code) than the data written so far.
  if (at_ >= out_.size()) {
    ok_ = false;
    return;
  }
  if (byte == 0) {
    close_block();
    return;
  }
  out_[at_++] = byte;
  if (++code_ == 0xFF) close_block();
}

std::optional<std::size_t> CobsWriter::finish() {
  if (!ok_ || code_at_ >= out_.size()) return std::nullopt;
  out_[code_at_] = code_;
  return at_;
}

std::optional<std::size_t> cobs_encode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  CobsWriter w(out);
  w.put(in);
  return w.finish();
}

std::optional<std::size_t> cobs_decode(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) {
  std::size_t from = 0;
  std::size_t to = 0;
  while (from < in.size()) {
    const std::uint8_t code = in[from++];
    if (code == 0 || from + code - 1 > in.size()) return std::nullopt;
    for (std::size_t k = 1; k < code; ++k) {
      const std::uint8_t b = in[from++];
      if (b == 0 || to >= out.size()) return std::nullopt;
      out[to++] = b;
    }
    // A full block (0xFF) carries no zero after it; the end of input carries none either.
    if (code != 0xFF && from < in.size()) {
      if (to >= out.size()) return std::nullopt;
      out[to++] = 0;
    }
  }
  return to;
}

}  // namespace turner::wire

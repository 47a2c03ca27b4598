#include "turner/hal/dynamixel/packet.hpp"

#include "turner/hal/dynamixel/crc16.hpp"

namespace turner::hal::dynamixel {
namespace {

constexpr std::uint8_t kHeader[kHeaderBytes] = {0xFF, 0xFF, 0xFD, 0x00};

// Appends a byte at out[n] if there is room; false when there is not.
bool append(std::span<std::uint8_t> out, std::size_t& n, std::uint8_t b) {
  if (n >= out.size()) return false;
  out[n++] = b;
  return true;
}

}  // namespace

const char* instruction_error_text(std::uint8_t error_byte) {
  switch (static_cast<InstructionError>(error_byte & 0x7Fu)) {
    case InstructionError::none: return (error_byte & kAlertBit) != 0 ? "hardware error alert" : "no error";
    case InstructionError::result_fail: return "result fail";
    case InstructionError::instruction: return "instruction error";
    case InstructionError::crc: return "CRC error";
    case InstructionError::data_range: return "data range error";
    case InstructionError::data_length: return "data length error";
    case InstructionError::data_limit: return "data limit error";
    case InstructionError::access: return "access error";
  }
  return "unknown error";
}

const char* decode_error_text(DecodeError e) {
  switch (e) {
    case DecodeError::none: return "none";
    case DecodeError::bad_crc: return "bad CRC";
    case DecodeError::bad_length: return "length too small";
    case DecodeError::too_long: return "packet too long";
    case DecodeError::bad_stuffing: return "bad byte stuffing";
  }
  return "unknown";
}

std::size_t encode(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params,
                   std::span<std::uint8_t> out) {
  std::size_t n = 0;
  for (const std::uint8_t b : kHeader) {
    if (!append(out, n, b)) return 0;
  }
  if (!append(out, n, id) || !append(out, n, 0) || !append(out, n, 0)) return 0;
  const std::size_t body = n;
  // From INST on: a byte completing FF FF FD gets an FD after it. The two bytes before INST
  // (the length) can never be FF FF for a packet this size, so the scan starts clean.
  std::uint8_t previous[2] = {0, 0};
  const auto put = [&](std::uint8_t b) {
    if (!append(out, n, b)) return false;
    const bool pattern = previous[0] == 0xFF && previous[1] == 0xFF && b == 0xFD;
    previous[0] = previous[1];
    previous[1] = b;
    if (!pattern) return true;
    previous[0] = previous[1] = 0;
    return append(out, n, 0xFD);
  };
  if (!put(static_cast<std::uint8_t>(instruction))) return 0;
  for (const std::uint8_t b : params) {
    if (!put(b)) return 0;
  }
  const std::size_t length = n - body + 2;
  if (length > 0xFFFF) return 0;
  out[5] = static_cast<std::uint8_t>(length);
  out[6] = static_cast<std::uint8_t>(length >> 8);
  const std::uint16_t crc = crc16(out.first(n));
  if (!append(out, n, static_cast<std::uint8_t>(crc)) || !append(out, n, static_cast<std::uint8_t>(crc >> 8))) return 0;
  return n;
}

void PacketDecoder::reset() {
  state_ = State::header;
  matched_ = 0;
  size_ = 0;
  crc_ = 0;
}

PacketDecoder::Result PacketDecoder::fail(DecodeError e) {
  reset();
  Result r;
  r.error = e;
  return r;
}

PacketDecoder::Result PacketDecoder::push(std::uint8_t byte) {
  switch (state_) {
    case State::header:
      if (byte == kHeader[matched_]) {
        ++matched_;
      } else {
        // FF FF FF …: the last two FFs may still start a header.
        matched_ = byte == 0xFF ? (matched_ == 2 ? 2 : 1) : 0;
      }
      if (matched_ == kHeaderBytes) {
        state_ = State::id;
        crc_ = crc16(kHeader);
      }
      return {};
    case State::id:
      id_ = byte;
      state_ = State::length_low;
      break;
    case State::length_low:
      length_ = byte;
      state_ = State::length_high;
      break;
    case State::length_high:
      length_ = static_cast<std::uint16_t>(length_ | (byte << 8));
      if (length_ < 3) return fail(DecodeError::bad_length);
      if (length_ > buffer_.size()) return fail(DecodeError::too_long);
      state_ = State::body;
      size_ = 0;
      break;
    case State::body:
      buffer_[size_++] = byte;
      if (size_ <= static_cast<std::size_t>(length_) - 2) crc_ = crc16_byte(crc_, byte);
      if (size_ == length_) return finish();
      return {};
  }
  crc_ = crc16_byte(crc_, byte);
  return {};
}

std::size_t PacketDecoder::push(std::span<const std::uint8_t> bytes, Result& result) {
  result = Result{};
  std::size_t i = 0;
  while (i < bytes.size()) {
    if (state_ != State::body) {
      result = push(bytes[i++]);
      if (result.complete || result.error != DecodeError::none) return i;
      continue;
    }
    const std::size_t crc_end = static_cast<std::size_t>(length_) - 2;
    const std::size_t wanted = static_cast<std::size_t>(length_) - size_;
    const std::size_t n = wanted < bytes.size() - i ? wanted : bytes.size() - i;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint8_t b = bytes[i + k];
      if (size_ < crc_end) crc_ = crc16_byte(crc_, b);
      buffer_[size_++] = b;
    }
    i += n;
    if (size_ == length_) {
      result = finish();
      return i;
    }
  }
  return i;
}

PacketDecoder::Result PacketDecoder::finish() {
  const std::size_t stuffed = static_cast<std::size_t>(length_) - 2;
  const auto received = static_cast<std::uint16_t>(buffer_[stuffed] | (buffer_[stuffed + 1] << 8));
  if (received != crc_) return fail(DecodeError::bad_crc);
  // Unstuff in place: the output never runs ahead of the input.
  std::size_t out = 0;
  for (std::size_t in = 0; in < stuffed; ++in) {
    const std::uint8_t b = buffer_[in];
    buffer_[out++] = b;
    const bool pattern = out >= 3 && buffer_[out - 3] == 0xFF && buffer_[out - 2] == 0xFF && b == 0xFD;
    if (!pattern) continue;
    if (in + 1 >= stuffed || buffer_[in + 1] != 0xFD) return fail(DecodeError::bad_stuffing);
    ++in;  // the inserted FD
  }
  Result r;
  r.complete = true;
  r.packet.id = id_;
  r.packet.instruction = static_cast<Instruction>(buffer_[0]);
  r.packet.params = std::span<const std::uint8_t>(buffer_.data() + 1, out - 1);
  state_ = State::header;
  matched_ = 0;
  return r;
}

}  // namespace turner::hal::dynamixel

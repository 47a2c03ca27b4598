// Dynamixel Protocol 2.0 packets, both directions:
//
//   FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAM … | CRC_L CRC_H
//
// LEN counts the bytes after it (INST, the parameters as sent, the CRC). A status packet is
// the instruction 0x55 whose first parameter is the error byte. Byte stuffing keeps the
// header pattern out of the body: wherever FF FF FD appears from INST on, an FD is inserted
// after it, LEN counts the inserted bytes and the CRC covers the packet as sent.
//
// Memory: encode() writes into the caller's span; the decoder holds one packet in the
// buffer it is given and hands out views into it. Nothing allocates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::hal::dynamixel {

enum class Instruction : std::uint8_t {
  ping = 0x01,
  read = 0x02,
  write = 0x03,
  reboot = 0x08,
  status = 0x55,
  sync_read = 0x82,
  sync_write = 0x83,
};

inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::size_t kHeaderBytes = 4;
// Header, ID, LEN, INST and CRC: what a packet carries besides its parameters.
inline constexpr std::size_t kOverheadBytes = kHeaderBytes + 1 + 2 + 1 + 2;

// The status packet's error byte: bit 7 says the servo has a hardware error (read its
// Hardware Error Status to learn which); bits 0–6 say why the instruction failed.
inline constexpr std::uint8_t kAlertBit = 0x80;
enum class InstructionError : std::uint8_t {
  none = 0,
  result_fail = 1,
  instruction = 2,
  crc = 3,
  data_range = 4,
  data_length = 5,
  data_limit = 6,
  access = 7,
};
const char* instruction_error_text(std::uint8_t error_byte);

// A packet's size on the wire for params unstuffed (stuffing can only add bytes).
constexpr std::size_t packet_bytes(std::size_t params) { return kOverheadBytes + params; }
// The most a packet of these parameters can take on the wire: every third byte stuffed.
constexpr std::size_t packet_capacity(std::size_t params) { return kOverheadBytes + params + (params + 1) / 3 + 1; }

// Writes the packet, stuffed, into out; its size, 0 when out is too small.
std::size_t encode(std::uint8_t id, Instruction instruction, std::span<const std::uint8_t> params,
                   std::span<std::uint8_t> out);

struct Packet {
  std::uint8_t id = 0;
  Instruction instruction = Instruction::status;
  std::span<const std::uint8_t> params;  // unstuffed

  // For status packets: the error byte and the data after it.
  [[nodiscard]] std::uint8_t error() const { return params.empty() ? 0 : params[0]; }
  [[nodiscard]] std::span<const std::uint8_t> data() const { return params.empty() ? params : params.subspan(1); }
};

enum class DecodeError : std::uint8_t {
  none,
  bad_crc,       // the packet arrived whole but its CRC does not match
  bad_length,    // LEN too small to hold INST and CRC
  too_long,      // LEN beyond the buffer: not a packet this bus sends
  bad_stuffing,  // FF FF FD followed by neither FD nor the end of a valid packet
};
const char* decode_error_text(DecodeError e);

// Finds packets in a byte stream, one byte at a time; bytes before a header are skipped, and
// after an error it looks for the next header.
class PacketDecoder {
 public:
  struct Result {
    bool complete = false;  // packet holds a whole, checked packet
    Packet packet;
    DecodeError error = DecodeError::none;
  };

  explicit PacketDecoder(std::span<std::uint8_t> buffer) : buffer_(buffer) {}

  Result push(std::uint8_t byte);
  // Takes bytes until a packet is complete, an error is found or they run out; how many it
  // took. The body of a packet is copied in one go, which is most of a status reply.
  std::size_t push(std::span<const std::uint8_t> bytes, Result& result);
  void reset();

 private:
  enum class State : std::uint8_t { header, id, length_low, length_high, body };
  Result finish();
  Result fail(DecodeError e);

  std::span<std::uint8_t> buffer_;
  State state_ = State::header;
  std::size_t matched_ = 0;  // header bytes seen so far
  std::uint8_t id_ = 0;
  std::uint16_t length_ = 0;
  std::size_t size_ = 0;   // body bytes stored in buffer_
  std::uint16_t crc_ = 0;  // over every byte before the CRC field, as received
};

}  // namespace turner::hal::dynamixel

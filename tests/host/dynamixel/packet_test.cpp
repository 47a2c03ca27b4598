// The Protocol 2.0 codec against the packets of the ROBOTIS e-manual's worked examples
// (instruction and status, every one with its CRC), byte stuffing both ways, and every
// malformed packet a bus can deliver.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "turner/hal/dynamixel/crc16.hpp"
#include "turner/hal/dynamixel/packet.hpp"

namespace turner::hal::dynamixel {
namespace {

std::vector<std::uint8_t> hex(const std::string& text) {
  std::vector<std::uint8_t> out;
  for (std::size_t at = 0; at + 1 < text.size();) {
    if (text[at] == ' ') {
      ++at;
      continue;
    }
    out.push_back(static_cast<std::uint8_t>(std::stoul(text.substr(at, 2), nullptr, 16)));
    at += 2;
  }
  return out;
}

std::vector<std::uint8_t> encoded(std::uint8_t id, Instruction i, const std::vector<std::uint8_t>& params) {
  std::vector<std::uint8_t> out(packet_capacity(params.size()));
  out.resize(encode(id, i, params, out));
  return out;
}

struct Decoded {
  std::vector<PacketDecoder::Result> packets;
  std::vector<DecodeError> errors;
  std::vector<std::vector<std::uint8_t>> params;
};

Decoded decode_all(const std::vector<std::uint8_t>& bytes) {
  std::vector<std::uint8_t> buffer(64);
  PacketDecoder d(buffer);
  Decoded out;
  for (const std::uint8_t b : bytes) {
    const PacketDecoder::Result r = d.push(b);
    if (r.error != DecodeError::none) out.errors.push_back(r.error);
    if (r.complete) {
      out.packets.push_back(r);
      out.params.emplace_back(r.packet.params.begin(), r.packet.params.end());
    }
  }
  return out;
}

TEST(DynamixelCrc, IsCrc16Buypass) {
  const std::string check = "123456789";
  EXPECT_EQ(crc16(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())), 0xFEE8);
  const auto ping = hex("FF FF FD 00 01 03 00 01");
  EXPECT_EQ(crc16(ping), 0x4E19);
  // Continuing a CRC equals computing it at once.
  EXPECT_EQ(crc16(std::span(ping).subspan(4), crc16(std::span(ping).first(4))), 0x4E19);
}

// Instruction packets as the e-manual writes them.
TEST(DynamixelPacket, EncodesTheManualsInstructionExamples) {
  EXPECT_EQ(encoded(1, Instruction::ping, {}), hex("FF FF FD 00 01 03 00 01 19 4E"));
  EXPECT_EQ(encoded(kBroadcastId, Instruction::ping, {}), hex("FF FF FD 00 FE 03 00 01 31 42"));
  EXPECT_EQ(encoded(1, Instruction::read, {0x84, 0x00, 0x04, 0x00}), hex("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15"));
  EXPECT_EQ(encoded(1, Instruction::write, {0x74, 0x00, 0x00, 0x02, 0x00, 0x00}),
            hex("FF FF FD 00 01 09 00 03 74 00 00 02 00 00 CA 89"));
  EXPECT_EQ(encoded(1, Instruction::reboot, {}), hex("FF FF FD 00 01 03 00 08 2F 4E"));
  EXPECT_EQ(encoded(kBroadcastId, Instruction::sync_read, {0x84, 0x00, 0x04, 0x00, 0x01, 0x02}),
            hex("FF FF FD 00 FE 09 00 82 84 00 04 00 01 02 CE FA"));
  EXPECT_EQ(encoded(kBroadcastId, Instruction::sync_write,
                    {0x74, 0x00, 0x04, 0x00, 0x01, 0x96, 0x00, 0x00, 0x00, 0x02, 0xAA, 0x00, 0x00, 0x00}),
            hex("FF FF FD 00 FE 11 00 83 74 00 04 00 01 96 00 00 00 02 AA 00 00 00 82 87"));
}

// Status packets as the e-manual writes them: encoded the same way and decoded back.
TEST(DynamixelPacket, EncodesAndDecodesTheManualsStatusExamples) {
  const auto ping_reply = hex("FF FF FD 00 01 07 00 55 00 06 04 26 65 5D");
  EXPECT_EQ(encoded(1, Instruction::status, {0x00, 0x06, 0x04, 0x26}), ping_reply);
  const auto read_reply = hex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0");
  const auto sync_reply_2 = hex("FF FF FD 00 02 08 00 55 00 1F 08 00 00 BA BE");
  const auto write_reply = hex("FF FF FD 00 01 04 00 55 00 A1 0C");
  std::vector<std::uint8_t> stream;
  for (const auto* p : {&ping_reply, &read_reply, &sync_reply_2, &write_reply})
    stream.insert(stream.end(), p->begin(), p->end());
  const Decoded d = decode_all(stream);
  ASSERT_EQ(d.packets.size(), 4u);
  EXPECT_TRUE(d.errors.empty());
  EXPECT_EQ(d.packets[0].packet.id, 1);
  EXPECT_EQ(d.packets[0].packet.instruction, Instruction::status);
  EXPECT_EQ(d.params[0], hex("00 06 04 26")) << "model 1030, firmware 38";
  EXPECT_EQ(d.params[1], hex("00 A6 00 00 00")) << "present position 166";
  EXPECT_EQ(d.packets[2].packet.id, 2);
  EXPECT_EQ(d.params[2], hex("00 1F 08 00 00")) << "present position 2079";
  EXPECT_EQ(d.params[3], hex("00"));
  // The error byte and the data after it.
  std::vector<std::uint8_t> buffer(64);
  PacketDecoder dec(buffer);
  PacketDecoder::Result last;
  for (const std::uint8_t b : read_reply) last = dec.push(b);
  ASSERT_TRUE(last.complete);
  EXPECT_EQ(last.packet.error(), 0);
  EXPECT_EQ(std::vector<std::uint8_t>(last.packet.data().begin(), last.packet.data().end()), hex("A6 00 00 00"));
}

// FF FF FD in the body gets an FD after it; LEN counts it; the CRC covers the stuffed bytes.
TEST(DynamixelPacket, StuffsTheHeaderPatternAndRemovesItAgain) {
  const auto write = encoded(1, Instruction::write, {0x74, 0x00, 0xFF, 0xFF, 0xFD, 0x00});
  EXPECT_EQ(write, hex("FF FF FD 00 01 0A 00 03 74 00 FF FF FD FD 00 21 E7"));
  const auto status = encoded(1, Instruction::status, {0x00, 0xFF, 0xFF, 0xFD, 0x00});
  EXPECT_EQ(status, hex("FF FF FD 00 01 09 00 55 00 FF FF FD FD 00 D8 9C"));
  const Decoded d = decode_all(status);
  ASSERT_EQ(d.packets.size(), 1u);
  EXPECT_EQ(d.params[0], hex("00 FF FF FD 00"));
  // Two patterns in a row and one at the very end of the parameters.
  const std::vector<std::uint8_t> tricky = {0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFD, 0xFF, 0xFF, 0xFF, 0xFD};
  const auto packet = encoded(7, Instruction::write, tricky);
  EXPECT_EQ(packet.size(), packet_bytes(tricky.size()) + 3);
  const Decoded t = decode_all(packet);
  ASSERT_EQ(t.packets.size(), 1u);
  EXPECT_EQ(t.params[0], tricky);
}

TEST(DynamixelPacket, EncodeRefusesAnOutputTooSmall) {
  std::vector<std::uint8_t> out(9);
  EXPECT_EQ(encode(1, Instruction::ping, {}, out), 0u);
  out.resize(10);
  EXPECT_EQ(encode(1, Instruction::ping, {}, out), 10u);
}

TEST(DynamixelPacket, SkipsNoiseAndFindsTheNextHeader) {
  auto stream = hex("00 FF 13 FF FF FF FD 00 01 04 00 55 00 A1 0C");
  const Decoded d = decode_all(stream);
  ASSERT_EQ(d.packets.size(), 1u);
  EXPECT_TRUE(d.errors.empty());
}

TEST(DynamixelPacket, RefusesABadCrcAndRecoversAtTheNextPacket) {
  auto bad = hex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C1");
  const auto good = hex("FF FF FD 00 02 08 00 55 00 1F 08 00 00 BA BE");
  bad.insert(bad.end(), good.begin(), good.end());
  const Decoded d = decode_all(bad);
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_EQ(d.errors[0], DecodeError::bad_crc);
  ASSERT_EQ(d.packets.size(), 1u);
  EXPECT_EQ(d.packets[0].packet.id, 2);
}

TEST(DynamixelPacket, RefusesAFlippedBodyBit) {
  auto p = hex("FF FF FD 00 01 08 00 55 00 A6 00 00 00 8C C0");
  p[9] ^= 0x01;
  const Decoded d = decode_all(p);
  EXPECT_TRUE(d.packets.empty());
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_EQ(d.errors[0], DecodeError::bad_crc);
}

TEST(DynamixelPacket, AShortPacketNeverCompletes) {
  const auto p = hex("FF FF FD 00 01 08 00 55 00 A6 00");
  const Decoded d = decode_all(p);
  EXPECT_TRUE(d.packets.empty());
  EXPECT_TRUE(d.errors.empty()) << "a packet still arriving is not an error";
}

TEST(DynamixelPacket, RefusesALengthTooSmallOrTooLarge) {
  EXPECT_EQ(decode_all(hex("FF FF FD 00 01 02 00 55 00")).errors, std::vector<DecodeError>{DecodeError::bad_length});
  EXPECT_EQ(decode_all(hex("FF FF FD 00 01 00 04 55")).errors, std::vector<DecodeError>{DecodeError::too_long});
}

TEST(DynamixelPacket, RefusesAPatternWithoutItsStuffing) {
  // FF FF FD 00 inside a body, not stuffed: with its CRC right, the stuffing is still wrong.
  std::vector<std::uint8_t> p = hex("FF FF FD 00 01 08 00 55 00 FF FF FD 00");
  const std::uint16_t crc = crc16(p);
  p.push_back(static_cast<std::uint8_t>(crc));
  p.push_back(static_cast<std::uint8_t>(crc >> 8));
  const Decoded d = decode_all(p);
  EXPECT_TRUE(d.packets.empty());
  ASSERT_EQ(d.errors.size(), 1u);
  EXPECT_EQ(d.errors[0], DecodeError::bad_stuffing);
}

TEST(DynamixelPacket, NamesTheStatusErrors) {
  EXPECT_STREQ(instruction_error_text(0x00), "no error");
  EXPECT_STREQ(instruction_error_text(0x80), "hardware error alert");
  EXPECT_STREQ(instruction_error_text(0x03), "CRC error");
  EXPECT_STREQ(instruction_error_text(0x87), "access error");
}

}  // namespace
}  // namespace turner::hal::dynamixel

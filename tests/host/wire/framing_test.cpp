#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "turner/wire/cobs.hpp"
#include "turner/wire/serial_frame.hpp"

namespace turner::wire {
namespace {

std::vector<std::uint8_t> random_bytes(std::size_t n, std::uint32_t seed, int zero_every = 7) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> v(n);
  for (auto& b : v) b = rng() % zero_every == 0 ? 0 : static_cast<std::uint8_t>(rng());
  return v;
}

TEST(Cobs, RoundTripsEveryLengthAroundTheBlockSize) {
  for (const std::size_t n : {0u, 1u, 2u, 253u, 254u, 255u, 508u, 509u, 1024u, 2100u}) {
    for (const int zeros : {2, 7, 100000}) {
      const std::vector<std::uint8_t> in = random_bytes(n, static_cast<std::uint32_t>(n), zeros);
      std::vector<std::uint8_t> enc(cobs_max_encoded(n));
      const auto e = cobs_encode(in, enc);
      ASSERT_TRUE(e) << n;
      enc.resize(*e);
      for (const std::uint8_t b : enc) ASSERT_NE(b, 0);
      std::vector<std::uint8_t> out(n + 1);
      const auto d = cobs_decode(enc, out);
      ASSERT_TRUE(d) << n;
      out.resize(*d);
      EXPECT_EQ(out, in) << n;
    }
  }
}

TEST(Cobs, RefusesAZeroInsideAndACodePastTheEnd) {
  std::vector<std::uint8_t> out(16);
  const std::uint8_t zero_inside[] = {3, 1, 0, 4};
  EXPECT_FALSE(cobs_decode(zero_inside, out));
  const std::uint8_t past_end[] = {5, 1, 2};
  EXPECT_FALSE(cobs_decode(past_end, out));
}

std::vector<std::uint8_t> frame_of(std::span<const std::uint8_t> packet) {
  std::vector<std::uint8_t> f(serial_frame_max_bytes(packet.size()));
  const auto n = encode_serial_frame(packet, f);
  EXPECT_TRUE(n);
  f.resize(*n);
  return f;
}

std::vector<std::vector<std::uint8_t>> decode_all(SerialFrameDecoder& d, std::span<const std::uint8_t> bytes) {
  std::vector<std::vector<std::uint8_t>> packets;
  for (const std::uint8_t b : bytes) {
    const auto r = d.push(b);
    if (!r.packet.empty()) packets.emplace_back(r.packet.begin(), r.packet.end());
  }
  return packets;
}

TEST(SerialFrame, CarriesPacketsBackToBack) {
  std::vector<std::uint8_t> buffer(kMaxSerialFrameBytes);
  SerialFrameDecoder d(buffer);
  const auto a = random_bytes(30, 1);
  const auto b = random_bytes(1030, 2);
  std::vector<std::uint8_t> stream = frame_of(a);
  const auto fb = frame_of(b);
  stream.insert(stream.end(), fb.begin(), fb.end());
  const auto packets = decode_all(d, stream);
  ASSERT_EQ(packets.size(), 2u);
  EXPECT_EQ(packets[0], a);
  EXPECT_EQ(packets[1], b);
}

TEST(SerialFrame, EveryByteCorruptedInTurnIsRefusedAndTheNextFrameStillArrives) {
  const auto packet = random_bytes(1029, 3);
  const auto good = frame_of(packet);
  std::vector<std::uint8_t> buffer(kMaxSerialFrameBytes);
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (const std::uint8_t flip : {0x01, 0x80, 0xFF}) {
      SerialFrameDecoder d(buffer);
      std::vector<std::uint8_t> stream = good;
      stream[i] ^= flip;
      for (int copies = 0; copies < 2; ++copies) stream.insert(stream.end(), good.begin(), good.end());
      const auto packets = decode_all(d, stream);
      // A corrupted delimiter joins the frame to the next one: either way nothing damaged
      // gets through, and once the stream is in step again the good frames do.
      for (const auto& p : packets) EXPECT_EQ(p, packet) << "byte " << i;
      EXPECT_GE(d.counters().errors(), 1u) << "byte " << i;
      EXPECT_FALSE(packets.empty()) << "byte " << i;
    }
  }
}

TEST(SerialFrame, TruncatedAndOverlongFramesAreCounted) {
  std::vector<std::uint8_t> buffer(64);
  SerialFrameDecoder d(buffer);
  const auto f = frame_of(random_bytes(20, 4));
  std::vector<std::uint8_t> truncated(f.begin(), f.begin() + 10);
  truncated.push_back(0);
  EXPECT_TRUE(decode_all(d, truncated).empty());
  EXPECT_EQ(d.counters().errors(), 1u);
  EXPECT_TRUE(decode_all(d, frame_of(random_bytes(100, 5))).empty());
  EXPECT_EQ(d.counters().too_long, 1u);
  EXPECT_EQ(decode_all(d, f).size(), 1u);
}

}  // namespace
}  // namespace turner::wire

#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <vector>

#include "turner/wire/isotp.hpp"

namespace turner::wire {
namespace {

struct Pair {
  std::vector<std::uint8_t> rx_a = std::vector<std::uint8_t>(5000), tx_a = std::vector<std::uint8_t>(5000);
  std::vector<std::uint8_t> rx_b = std::vector<std::uint8_t>(5000), tx_b = std::vector<std::uint8_t>(5000);
  IsoTpChannel a{0x701, 0x702, rx_a, tx_a};
  IsoTpChannel b{0x702, 0x701, rx_b, tx_b};
  std::uint32_t now = 0;
};

// Moves frames between the two channels until both are quiet; `tamper` may drop, repeat or
// swap frames from a to b. Returns the packets b received.
template <typename Tamper>
std::vector<std::vector<std::uint8_t>> run(Pair& p, Tamper tamper) {
  std::vector<std::vector<std::uint8_t>> got;
  for (int round = 0; round < 100000; ++round) {
    std::deque<CanFrame> a_to_b;
    while (const auto f = p.a.next_frame(p.now)) {
      a_to_b.push_back(*f);
      p.a.frame_sent(p.now);
    }
    tamper(a_to_b);
    bool moved = !a_to_b.empty();
    for (const CanFrame& f : a_to_b) {
      if (p.b.on_frame(f, p.now) == IsoTpEvent::packet_ready)
        got.emplace_back(p.b.packet().begin(), p.b.packet().end());
    }
    while (const auto f = p.b.next_frame(p.now)) {
      p.b.frame_sent(p.now);
      p.a.on_frame(*f, p.now);
      moved = true;
    }
    if (!moved && !p.a.sending()) break;
    ++p.now;
  }
  return got;
}

std::vector<std::uint8_t> bytes(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return v;
}

TEST(IsoTp, CarriesSingleFirstConsecutiveAndEscapedLengths) {
  for (const std::size_t n : {1u, 7u, 8u, 13u, 14u, 100u, 2054u, 4095u, 4096u, 4999u}) {
    Pair p;
    const auto packet = bytes(n);
    ASSERT_TRUE(p.a.send(packet));
    const auto got = run(p, [](auto&) {});
    ASSERT_EQ(got.size(), 1u) << n;
    EXPECT_EQ(got[0], packet) << n;
    EXPECT_EQ(p.a.counters().packets_sent, 1u);
  }
}

TEST(IsoTp, FrameCountsMatchTheStandard) {
  Pair p;
  ASSERT_TRUE(p.a.send(bytes(2054)));
  run(p, [](auto&) {});
  // First frame 6 bytes, then ⌈2048 / 7⌉ consecutive frames; one flow control back.
  EXPECT_EQ(p.a.counters().frames_sent, 1u + 293u);
  EXPECT_EQ(p.b.counters().frames_sent, 1u);
}

TEST(IsoTp, ALostConsecutiveFrameIsASequenceError) {
  Pair p;
  ASSERT_TRUE(p.a.send(bytes(100)));
  int seen = 0;
  const auto got = run(p, [&](std::deque<CanFrame>& frames) {
    for (auto it = frames.begin(); it != frames.end(); ++it) {
      if ((it->data[0] >> 4) == 2 && ++seen == 3) {
        frames.erase(it);
        break;
      }
    }
  });
  EXPECT_TRUE(got.empty());
  EXPECT_GE(p.b.counters().errors, 1u);
}

TEST(IsoTp, DuplicatedAndReorderedFramesAreRefused) {
  for (const bool duplicate : {true, false}) {
    Pair p;
    ASSERT_TRUE(p.a.send(bytes(100)));
    bool done = false;
    const auto got = run(p, [&](std::deque<CanFrame>& frames) {
      if (done || frames.size() < 4) return;
      if (duplicate) {
        frames.insert(frames.begin() + 2, frames[1]);
      } else {
        std::swap(frames[1], frames[2]);
      }
      done = true;
    });
    EXPECT_TRUE(got.empty()) << (duplicate ? "duplicated" : "reordered");
    EXPECT_GE(p.b.counters().errors, 1u);
  }
}

TEST(IsoTp, APacketLargerThanTheReceiverIsRefusedWithOverflow) {
  std::vector<std::uint8_t> small_rx(64), rx_a(5000), tx_a(5000), tx_b(64);
  IsoTpChannel a{0x701, 0x702, rx_a, tx_a};
  IsoTpChannel b{0x702, 0x701, small_rx, tx_b};
  ASSERT_TRUE(a.send(bytes(100)));
  const auto ff = a.next_frame(0);
  a.frame_sent(0);
  EXPECT_EQ(b.on_frame(*ff, 0), IsoTpEvent::overflow);
  const auto fc = b.next_frame(0);
  ASSERT_TRUE(fc);
  EXPECT_EQ(fc->data[0], 0x32);
  b.frame_sent(0);
  EXPECT_EQ(a.on_frame(*fc, 0), IsoTpEvent::send_refused);
  EXPECT_FALSE(a.sending());
}

TEST(IsoTp, NoFlowControlTimesOut) {
  Pair p;
  ASSERT_TRUE(p.a.send(bytes(100)));
  p.a.next_frame(0);
  p.a.frame_sent(0);
  EXPECT_EQ(p.a.poll(kIsoTpTimeout_ms), IsoTpEvent::none);
  EXPECT_EQ(p.a.poll(kIsoTpTimeout_ms + 1), IsoTpEvent::send_timeout);
  EXPECT_FALSE(p.a.sending());
}

}  // namespace
}  // namespace turner::wire

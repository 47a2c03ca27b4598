// The firmware application against modelled arms: uploads refused for each kind of damage
// with the old model still active, mode entry rules, SAFE on link loss, and the protocol's
// promises (one reply per request, the replay rule, hello's versions, the chunk size), some of
// them over the serial transport as a host meets them.
#include <gtest/gtest.h>

#include <string>

#include "device_rig.hpp"
#include "serial_pipe.hpp"
#include "test_blobs.hpp"

namespace turner::testing {
namespace {

std::string text(const wire::DeviceError& e) {
  std::array<char, 256> t{};
  wire::describe(e, t);
  return t.data();
}

class Device : public ::testing::Test {
 protected:
  Device() : storage(flash.bytes, kSectorBytes), rig(storage) {
    old_model = int8_model(1, 4, 10);
    EXPECT_FALSE(rig.flash(old_model));
    old_crc = rig.store.identity().crc;
  }
  void expect_old_model_active() {
    const wire::Status s = rig.status();
    EXPECT_TRUE(s.model.present && s.model.confirmed);
    EXPECT_EQ(s.model.crc, old_crc);
  }

  Flash flash;
  hal::RamFlash storage;
  DeviceRig<> rig;
  std::vector<std::uint8_t> old_model;
  std::uint32_t old_crc = 0;
};

TEST_F(Device, AFlashedModelBecomesActiveAndConfirmed) {
  const std::vector<std::uint8_t> next = int8_model(2, 8, 11);
  EXPECT_FALSE(rig.flash(next));
  const wire::Status s = rig.status();
  EXPECT_EQ(s.model.crc, nn::parse_model_blob(next)->crc);
  EXPECT_TRUE(s.model.confirmed);
  EXPECT_EQ(s.model.layers, 2);
  EXPECT_EQ(s.model.generation, 2u);
  EXPECT_NE(s.model.slot, 0) << "the second model goes to the other slot";
}

TEST_F(Device, EveryByteOfAnUploadCorruptedInTurnIsRefusedWithTheOldModelKept) {
  const std::vector<std::uint8_t> next = int8_model(1, 4, 12);
  std::size_t refused = 0;
  for (std::size_t i = 0; i < next.size(); ++i) {
    std::vector<std::uint8_t> damaged = next;
    damaged[i] ^= 0x5A;
    const auto e = rig.flash(damaged);
    ASSERT_TRUE(e) << "byte " << i << " corrupted was accepted";
    EXPECT_EQ(e->code, wire::ErrorCode::blob_refused) << "byte " << i << ": " << text(*e);
    ++refused;
    ASSERT_EQ(rig.store.identity().crc, old_crc) << "byte " << i;
  }
  expect_old_model_active();
  std::printf("%zu of %zu single-byte corruptions refused\n", refused, next.size());
}

TEST_F(Device, DamageInTransitIsCaughtByTheTransferCrc) {
  const std::vector<std::uint8_t> next = int8_model(1, 4, 13);
  const wire::UploadBegin begin{static_cast<std::uint32_t>(next.size()), wire::upload_crc(next)};
  ASSERT_FALSE(wire::decode_error(rig.ask([&](auto out) { return wire::encode(begin, out); })));
  std::vector<std::uint8_t> damaged = next;
  damaged[100] ^= 1;
  for (std::size_t at = 0; at < damaged.size(); at += 1024) {
    const wire::UploadChunk c{
        static_cast<std::uint32_t>(at),
        std::span<const std::uint8_t>(damaged).subspan(at, std::min<std::size_t>(1024, damaged.size() - at))};
    ASSERT_FALSE(wire::decode_error(rig.ask([&](auto out) { return wire::encode(c, out); })));
  }
  const auto e = rig.commit();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::transfer_crc) << text(*e);
  EXPECT_EQ(e->a, wire::upload_crc(damaged)) << "a: the CRC of what arrived";
  EXPECT_EQ(e->b, begin.crc) << "b: the CRC announced";
  expect_old_model_active();
}

TEST_F(Device, TruncatedUploadsAreRefused) {
  const std::vector<std::uint8_t> next = int8_model(1, 4, 14);
  // Stopped early: committed before the last chunk.
  const wire::UploadBegin begin{static_cast<std::uint32_t>(next.size()), wire::upload_crc(next)};
  rig.ask([&](auto out) { return wire::encode(begin, out); });
  const wire::UploadChunk c{0, std::span<const std::uint8_t>(next).first(1024)};
  rig.ask([&](auto out) { return wire::encode(c, out); });
  auto e = rig.commit();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::upload_incomplete) << text(*e);
  EXPECT_NE(text(*e).find("1024 of"), std::string::npos) << text(*e);
  // Cut short consistently: the size and CRC announced for fewer bytes than the blob holds.
  for (const std::size_t keep : {std::size_t{10}, std::size_t{104}, next.size() / 2, next.size() - 4}) {
    e = rig.flash(std::span<const std::uint8_t>(next).first(keep));
    ASSERT_TRUE(e) << keep;
    EXPECT_EQ(e->code, wire::ErrorCode::blob_refused) << keep << ": " << text(*e);
  }
  expect_old_model_active();
}

TEST_F(Device, DuplicatedPacketsAreAnsweredOnceAndReorderedChunksRefused) {
  const std::vector<std::uint8_t> next = int8_model(1, 4, 15);
  const std::span<const std::uint8_t> blob(next);
  const wire::UploadBegin begin{static_cast<std::uint32_t>(next.size()), wire::upload_crc(next)};
  rig.ask([&](auto out) { return wire::encode(begin, out); });
  std::array<std::uint8_t, 1100> m{};
  const std::size_t n = wire::encode(wire::UploadChunk{0, blob.first(1024)}, m);
  const std::span<const std::uint8_t> chunk0(m.data(), n);
  const std::uint8_t seq = ++rig.sequence;
  const auto first = rig.request_as(seq, chunk0);
  const auto again = rig.request_as(seq, chunk0);  // the same packet twice (a resend)
  EXPECT_EQ(wire::decode_chunk_ack(first), 1024u);
  EXPECT_EQ(first, again) << "a duplicate gets the same reply and is not written twice";
  // The same chunk under a new sequence number is a replay, not a resend.
  auto e = wire::decode_error(rig.request(chunk0));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::chunk_out_of_order) << text(*e);
  // Chunks swapped: the third arrives before the second.
  rig.ask([&](auto out) { return wire::encode(begin, out); });
  rig.ask([&](auto out) { return wire::encode(wire::UploadChunk{0, blob.first(1024)}, out); });
  e = wire::decode_error(rig.ask([&](auto out) {
    return wire::encode(wire::UploadChunk{2048, blob.subspan(2048, 100)}, out);
  }));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::chunk_out_of_order);
  EXPECT_NE(text(*e).find("offset 2048 arrived, 1024 was expected"), std::string::npos) << text(*e);
  expect_old_model_active();
}

TEST_F(Device, AWrongShapeModelIsRefused) {
  for (const auto& [blob, what] :
       {std::pair{int8_model(3, 8, 16), "three layers"}, std::pair{int8_model(1, 132, 17), "132 units"},
        std::pair{float_model(1, 8, 18), "a float blob"}}) {
    const auto e = rig.flash(blob);
    ASSERT_TRUE(e) << what;
    EXPECT_EQ(e->code, wire::ErrorCode::wrong_shape) << what << ": " << text(*e);
  }
  expect_old_model_active();
}

TEST_F(Device, ABlobWhoseSelfTestFailsIsRefused) {
  const auto e = rig.flash(with_wrong_self_test(int8_model(1, 4, 19), 1, 4));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::self_test_failed) << text(*e);
  EXPECT_NE(text(*e).find("failed its self-test"), std::string::npos);
  expect_old_model_active();
}

TEST_F(Device, ALargerBlobThanTheSlotIsRefusedAtBegin) {
  const wire::UploadBegin begin{static_cast<std::uint32_t>(kSlotBytes), 0};
  const auto e = wire::decode_error(rig.ask([&](auto out) { return wire::encode(begin, out); }));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::upload_too_large);
  EXPECT_NE(text(*e).find("train a smaller model"), std::string::npos) << text(*e);
}

TEST_F(Device, AnEmptyUploadIsRefusedAsNoModelAtAll) {
  const wire::UploadBegin begin{0, 0};
  const auto e = wire::decode_error(rig.ask([&](auto out) { return wire::encode(begin, out); }));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::upload_too_large);
  EXPECT_NE(text(*e).find("the upload is empty (0 bytes), not a model"), std::string::npos) << text(*e);
  EXPECT_EQ(text(*e).find("smaller"), std::string::npos) << text(*e);
}

TEST_F(Device, ModesEnterOnlyFromIdleAndSafeIsLatched) {
  auto e = rig.set_mode(wire::Mode::autonomous);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::no_task);
  EXPECT_FALSE(rig.set_mode(wire::Mode::teleop));
  rig.tick(10);
  e = rig.set_mode(wire::Mode::autonomous);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::mode_refused) << text(*e);
  e = rig.commit();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::not_idle);
  EXPECT_FALSE(rig.set_mode(wire::Mode::safe));
  e = rig.set_mode(wire::Mode::teleop);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::safe_latched) << text(*e);
  EXPECT_FALSE(rig.set_mode(wire::Mode::idle));
  EXPECT_EQ(rig.status().mode, wire::Mode::idle);
}

TEST_F(Device, AutonomousWithoutAModelIsRefused) {
  Flash empty;
  hal::RamFlash storage2(empty.bytes, kSectorBytes);
  DeviceRig fresh(storage2);
  fresh.ask([](auto out) { return wire::encode_set_task({0.5f, 0.0f, 8.0f}, out); });
  const auto e = fresh.set_mode(wire::Mode::autonomous);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::no_model);
}

TEST_F(Device, LinkLossInAutonomousEntersSafeWithinTheTimeout) {
  ASSERT_FALSE(wire::decode_error(rig.ask([](auto out) { return wire::encode_set_task({0.5f, 0.0f, 8.0f}, out); })));
  ASSERT_FALSE(rig.set_mode(wire::Mode::autonomous));
  // The host keeps the link for half a second, then falls silent.
  for (int k = 0; k < 250; ++k) {
    rig.tick();
    if (k % 25 == 0) rig.ask([](auto out) { return wire::encode_bare(wire::MessageType::heartbeat, out); });
  }
  ASSERT_EQ(rig.app->mode(), wire::Mode::autonomous) << wire::safe_reason_text(rig.status().safe_reason);
  int ticks = 0;
  while (rig.app->mode() == wire::Mode::autonomous && ticks < 1000) {
    rig.tick();
    ++ticks;
  }
  const wire::Status s = rig.status();
  EXPECT_EQ(s.mode, wire::Mode::safe);
  EXPECT_EQ(s.safe_reason, wire::SafeReason::link_lost);
  EXPECT_LE(ticks, static_cast<int>(firmware::kLinkTimeoutTicks) + 25 + 1);
  std::printf("SAFE %d ticks (%d ms) after the last packet; timeout %u ms\n", ticks + 24, 2 * (ticks + 24),
              2 * firmware::kLinkTimeoutTicks);
  auto e = rig.set_mode(wire::Mode::autonomous);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::safe_latched);
}

TEST_F(Device, TelemetryFollowsTheDecimationAndIsNumbered) {
  ASSERT_FALSE(wire::decode_error(rig.ask([](auto out) { return wire::encode_set_telemetry(5, out); })));
  rig.tick(100);
  ASSERT_EQ(rig.pipe.telemetry.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) EXPECT_EQ(rig.pipe.telemetry[k].sequence, k);
  EXPECT_FALSE(rig.pipe.telemetry[0].has_leader);
  rig.set_mode(wire::Mode::teleop);
  rig.pipe.accept_telemetry = false;
  rig.tick(10);
  EXPECT_EQ(rig.status().telemetry_dropped, 2u);
  rig.pipe.accept_telemetry = true;
  rig.tick(5);
  EXPECT_TRUE(rig.pipe.telemetry.back().has_leader);
  EXPECT_EQ(rig.pipe.telemetry.back().sequence, 22) << "dropped samples leave a gap the host sees";
  const auto e = wire::decode_error(rig.ask([](auto out) { return wire::encode_set_telemetry(501, out); }));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::bad_decimation);
}

TEST_F(Device, IdleHoldsTheArmsWithoutOverruns) {
  rig.tick(500);
  const wire::Status s = rig.status();
  EXPECT_EQ(s.mode, wire::Mode::idle) << wire::safe_reason_text(s.safe_reason);
  EXPECT_EQ(s.overruns, 0u);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_NEAR(rig.bus.plant(hal::Arm::follower).theta()[j], DeviceRig<>::kStart[j], 0.02f) << "joint " << j + 1;
  }
}

// An upload announced with crc; the first error the device answers, or nothing.
std::optional<wire::DeviceError> upload_as(DeviceRig<>& rig, std::span<const std::uint8_t> blob, std::uint32_t crc) {
  const wire::UploadBegin begin{static_cast<std::uint32_t>(blob.size()), crc};
  if (auto e = wire::decode_error(rig.ask([&](auto out) { return wire::encode(begin, out); }))) return e;
  for (std::size_t at = 0; at < blob.size(); at += 1024) {
    const wire::UploadChunk c{static_cast<std::uint32_t>(at),
                              blob.subspan(at, std::min<std::size_t>(1024, blob.size() - at))};
    if (auto e = wire::decode_error(rig.ask([&](auto out) { return wire::encode(c, out); }))) return e;
  }
  return rig.commit();
}

TEST_F(Device, TheUploadAnnouncesTheBlobsOwnCrcAndAnotherModelIsRefused) {
  const std::vector<std::uint8_t> next = int8_model(1, 4, 21);
  const std::uint32_t identity = nn::parse_model_blob(next)->crc;
  ASSERT_EQ(wire::upload_crc(next), identity) << "an intact blob's own CRC: the CRC-32 of the bytes before its last 4";
  EXPECT_FALSE(upload_as(rig, next, identity)) << "the blob's own CRC announced";
  EXPECT_EQ(rig.status().model.crc, identity) << "the model announced is the one now active";

  // The CRC of the whole file is the same residue for every intact blob: it names no model.
  const std::vector<std::uint8_t> other = int8_model(1, 4, 22);
  ASSERT_EQ(codec::crc32(other), codec::crc32(next));
  auto e = upload_as(rig, other, codec::crc32(other));
  ASSERT_TRUE(e) << "the residue was taken for a model's CRC";
  EXPECT_EQ(e->code, wire::ErrorCode::transfer_crc) << text(*e);
  EXPECT_EQ(e->a, wire::upload_crc(other));
  EXPECT_EQ(e->b, 0x2144DF1Cu);
  // An intact model other than the one announced.
  e = upload_as(rig, other, identity);
  ASSERT_TRUE(e) << "another model than the one announced was committed";
  EXPECT_EQ(e->code, wire::ErrorCode::transfer_crc) << text(*e);
  EXPECT_EQ(rig.status().model.crc, identity);
}

TEST_F(Device, AReusedSequenceNumberWithAnotherMessageIsCarriedOut) {
  const std::uint8_t seq = ++rig.sequence;
  const std::uint8_t status[] = {static_cast<std::uint8_t>(wire::MessageType::status)};
  ASSERT_TRUE(wire::decode_status(rig.request_as(seq, status)));
  std::array<std::uint8_t, 8> m{};
  const std::size_t n = wire::encode_set_telemetry(250, m);
  const auto reply = rig.request_as(seq, std::span<const std::uint8_t>(m.data(), n));
  EXPECT_EQ(wire::message_type(reply), wire::MessageType::ack) << "the status reply again";
  EXPECT_EQ(rig.status().decimation, 250) << "the set_telemetry was not carried out";

  // The same message under the same number is a resend: answered from memory, not run again.
  const std::uint8_t again = ++rig.sequence;
  const auto first = rig.request_as(again, status);
  rig.tick(3);
  EXPECT_EQ(rig.request_as(again, status), first) << "a resent status was run again (its ticks moved on)";
}

TEST_F(Device, AHeartbeatOfAnotherLengthIsMalformed) {
  const std::uint8_t longer[] = {static_cast<std::uint8_t>(wire::MessageType::heartbeat), 0};
  const auto e = wire::decode_error(rig.request(longer));
  ASSERT_TRUE(e) << "a 2-byte heartbeat was acknowledged";
  EXPECT_EQ(e->code, wire::ErrorCode::malformed);
  EXPECT_EQ(e->a, 0x06u);
  EXPECT_EQ(e->b, 2u);
  EXPECT_EQ(wire::message_type(rig.request(std::span<const std::uint8_t>(longer).first(1))), wire::MessageType::ack);
}

TEST_F(Device, HelloPicksTheNewestCommonVersionAndARefusalSaysWhichSideToUpdate) {
  constexpr int oldest = wire::kOldestProtocolVersion;
  constexpr int newest = wire::kProtocolVersion;
  const auto hello = [&](int from, int to) {
    const wire::Hello h{static_cast<std::uint8_t>(from), static_cast<std::uint8_t>(to)};
    return rig.ask([&](auto out) { return wire::encode(h, out); });
  };
  for (const auto& [from, to] : {std::pair{oldest - 1, newest}, std::pair{oldest, newest + 6}}) {
    const auto r = wire::decode_hello_reply(hello(from, to));
    ASSERT_TRUE(r) << "hello " << from << ".." << to << " refused";
    EXPECT_EQ(r->version, newest);
  }
  // A tool older than the device: its newest and the device's oldest.
  auto e = wire::decode_error(hello(oldest - 2, oldest - 1));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::version_unsupported);
  EXPECT_EQ(e->a, static_cast<std::uint32_t>(oldest - 1));
  EXPECT_EQ(e->b, static_cast<std::uint32_t>(oldest));
  EXPECT_NE(text(*e).find("): update the tool"), std::string::npos) << text(*e);
  // A tool newer than the device: its oldest and the device's newest.
  e = wire::decode_error(hello(newest + 1, newest + 2));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, wire::ErrorCode::version_unsupported);
  EXPECT_EQ(e->a, static_cast<std::uint32_t>(newest + 1));
  EXPECT_EQ(e->b, static_cast<std::uint32_t>(newest));
  const std::string said = "tool from " + std::to_string(newest + 1) + ", device up to " + std::to_string(newest);
  EXPECT_NE(text(*e).find(said + "): update the firmware"), std::string::npos) << text(*e);
}

// The device behind its serial transport: every packet framed and unframed as on the wire.
class SerialDevice : public ::testing::Test {
 protected:
  SerialDevice() : storage(flash.bytes, kSectorBytes), rig(storage) {}

  Flash flash;
  hal::RamFlash storage;
  DeviceRig<hal::RamFlash, SerialPipe> rig;
};

TEST_F(SerialDevice, AChunkLargerThanHelloAdvertisesIsRefused) {
  const auto hello = wire::decode_hello_reply(rig.ask([](auto out) { return wire::encode(wire::Hello{}, out); }));
  ASSERT_TRUE(hello);
  ASSERT_EQ(hello->max_chunk, 1024);
  const std::vector<std::uint8_t> blob = int8_model(1, 4, 23);
  const std::span<const std::uint8_t> b(blob);
  const wire::UploadBegin begin{static_cast<std::uint32_t>(blob.size()), wire::upload_crc(blob)};
  ASSERT_FALSE(wire::decode_error(rig.ask([&](auto out) { return wire::encode(begin, out); })));
  const auto e = wire::decode_error(rig.ask([&](auto out) {
    return wire::encode(wire::UploadChunk{0, b.first(2048)}, out);
  }));
  ASSERT_TRUE(e) << "a 2048-byte chunk was taken on a link that advertises 1024";
  EXPECT_EQ(e->code, wire::ErrorCode::chunk_too_large);
  EXPECT_EQ(e->a, 2048u);
  EXPECT_EQ(e->b, 1024u);
  EXPECT_NE(text(*e).find("2048 bytes is larger than the 1024 this link takes"), std::string::npos) << text(*e);
  EXPECT_EQ(rig.status().upload_received, 0u) << "a refused chunk leaves the upload as it was";
  for (std::size_t at = 0; at < blob.size(); at += 1024) {
    const wire::UploadChunk c{static_cast<std::uint32_t>(at),
                              b.subspan(at, std::min<std::size_t>(1024, blob.size() - at))};
    ASSERT_FALSE(wire::decode_error(rig.ask([&](auto out) { return wire::encode(c, out); })));
  }
  EXPECT_FALSE(rig.commit());
}

TEST_F(SerialDevice, APacketHoldingOnlyASequenceNumberIsAnsweredMalformed) {
  const auto e = wire::decode_error(rig.request_as(7, {}));
  ASSERT_TRUE(e) << "no reply to a packet of its sequence number alone";
  EXPECT_EQ(e->code, wire::ErrorCode::malformed);
  EXPECT_EQ(e->a, 0u);
  EXPECT_EQ(e->b, 0u);
  EXPECT_NE(text(*e).find("a sequence number and no message"), std::string::npos) << text(*e);
  EXPECT_EQ(rig.status().link_errors, 0u) << "an intact frame is no link error";
}

TEST_F(SerialDevice, PacketsTooLongForTheDeviceAreDroppedAndCounted) {
  // Zeros cost COBS no extra bytes, so these frames fit the receiver's 2068-byte buffer and
  // only their packets are too long: 2055 and 2063 bytes against the 2054 a packet may have.
  // The 2064-byte one does not fit the buffer.
  for (const std::size_t packet : {std::size_t{2055}, std::size_t{2063}, std::size_t{2064}}) {
    std::vector<std::uint8_t> message(packet - 1, 0);
    message[0] = static_cast<std::uint8_t>(wire::MessageType::upload_chunk);
    EXPECT_TRUE(rig.request(message).empty()) << packet << " bytes: answered";
  }
  EXPECT_EQ(rig.status().link_errors, 3u) << "a packet too long went uncounted";
}

TEST_F(SerialDevice, RequestsAreCarriedOutWhileTheHostDoesNotReadAndLostRepliesCounted) {
  ASSERT_FALSE(wire::decode_error(rig.ask([](auto out) { return wire::encode_set_telemetry(1, out); })));
  rig.pipe.line.host_reads = false;
  rig.tick(100);  // telemetry fills the transmit buffer, all but what is kept for replies
  constexpr std::size_t kStatusRequests = 5;
  for (std::size_t k = 0; k < kStatusRequests; ++k) {
    rig.ask([](auto out) { return wire::encode_bare(wire::MessageType::status, out); });
  }
  rig.ask([](auto out) { return wire::encode_set_telemetry(0, out); });
  EXPECT_EQ(rig.app->status().decimation, 0) << "a request waited for the host to read";

  rig.pipe.line.host_reads = true;
  rig.tick();
  const std::size_t answered = rig.pipe.to_host.size();
  rig.pipe.to_host.clear();
  const wire::Status s = rig.status();
  EXPECT_GT(s.telemetry_dropped, 0u);
  EXPECT_GT(s.replies_dropped, 0u);
  EXPECT_EQ(answered + s.replies_dropped, kStatusRequests + 1) << "every reply arrives or is counted";
  std::printf("%zu of %zu replies reached a host that did not read, %u dropped and counted\n", answered,
              kStatusRequests + 1, s.replies_dropped);
}

}  // namespace
}  // namespace turner::testing

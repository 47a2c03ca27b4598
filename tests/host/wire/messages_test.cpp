#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "turner/wire/messages.hpp"
#include "turner/wire/telemetry.hpp"

namespace turner::wire {
namespace {

TEST(Messages, StatusRoundTrips) {
  Status s;
  s.mode = Mode::autonomous;
  s.safe_reason = SafeReason::none;
  s.model = {true, true, 1, 7, 0xDEADBEEF, 230000, 2, 128, 0.004f};
  s.task_set = true;
  s.task = {0.5f, -0.05f, 8.0f};
  s.ticks = 123456;
  s.overruns = 2;
  s.worst_tick_us = 310;
  s.decimation = 1;
  s.telemetry_sent = 99;
  s.link_errors = 3;
  s.joint_fault = {JointFaultKind::hardware_error, 1, 2, 3, 0x20};
  s.bus_cycle_us = 812;
  s.bus_cycle_mean_us = 640;
  s.replies_dropped = 4;
  std::array<std::uint8_t, 128> buf{};
  const std::size_t n = encode(s, buf);
  ASSERT_EQ(n, 89u) << "version 3's status reply";
  const auto d = decode_status(std::span<const std::uint8_t>(buf.data(), n));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->mode, Mode::autonomous);
  EXPECT_EQ(d->model.crc, 0xDEADBEEFu);
  EXPECT_EQ(d->model.units, 128);
  EXPECT_EQ(d->task.completion_time_s, 8.0f);
  EXPECT_EQ(d->worst_tick_us, 310u);
  EXPECT_EQ(d->joint_fault.kind, JointFaultKind::hardware_error);
  EXPECT_EQ(d->joint_fault.servo_id, 3);
  EXPECT_EQ(d->joint_fault.code, 0x20);
  EXPECT_EQ(d->bus_cycle_us, 812u);
  EXPECT_EQ(d->bus_cycle_mean_us, 640u);
  EXPECT_EQ(d->replies_dropped, 4u);
  EXPECT_EQ(buf[85], 4) << "replies_dropped follows the bus cycle, at offset 85";
  buf[72] = 200;  // a fault kind no version knows
  EXPECT_FALSE(decode_status(std::span<const std::uint8_t>(buf.data(), n))) << "an unknown fault kind is refused";
  buf[72] = static_cast<std::uint8_t>(JointFaultKind::hardware_error);
  EXPECT_FALSE(decode_status(std::span<const std::uint8_t>(buf.data(), n - 1))) << "a short message is refused";
}

TEST(Messages, ErrorsCarryTheBlobParsersFinding) {
  DeviceError e{ErrorCode::blob_refused};
  e.blob = {nn::blob::Field::crc, nn::blob::Problem::wrong_value, 0, 0, 0x1234, 0x5678, 0};
  std::array<std::uint8_t, 64> buf{};
  const std::size_t n = encode(e, buf);
  const auto d = decode_error(std::span<const std::uint8_t>(buf.data(), n));
  ASSERT_TRUE(d);
  std::array<char, 256> text{};
  describe(*d, text);
  EXPECT_NE(std::string(text.data()).find("CRC-32"), std::string::npos) << text.data();
}

TEST(Messages, AVersionRefusalFromAnOlderDeviceAsksForAFirmwareUpdate) {
  // What a version 2 device answers this tool's hello (3..3): the host's newest and its own oldest.
  std::array<char, 256> text{};
  describe(DeviceError{ErrorCode::version_unsupported, 3, 2}, text);
  EXPECT_NE(std::string(text.data()).find("device up to 2): update the firmware"), std::string::npos) << text.data();
  describe(DeviceError{ErrorCode::version_unsupported, 2, 3}, text);
  EXPECT_NE(std::string(text.data()).find("tool up to 2, device from 3): update the tool"), std::string::npos)
      << text.data();
}

TEST(Messages, ChunkCarriesItsBytes) {
  const std::array<std::uint8_t, 5> data = {1, 0, 2, 0, 3};
  std::array<std::uint8_t, 64> buf{};
  const std::size_t n = encode(UploadChunk{4096, data}, buf);
  const auto c = decode_upload_chunk(std::span<const std::uint8_t>(buf.data(), n));
  ASSERT_TRUE(c);
  EXPECT_EQ(c->offset, 4096u);
  EXPECT_TRUE(std::equal(c->bytes.begin(), c->bytes.end(), data.begin(), data.end()));
}

TelemetrySample sample(bool leader) {
  TelemetrySample s;
  s.sequence = 300;
  s.mode = leader ? Mode::teleop : Mode::idle;
  s.has_leader = leader;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    s.follower.theta[j] = 0.1f * static_cast<float>(j) - 0.3f;
    s.follower.omega[j] = -1.5f + 0.25f * static_cast<float>(j);
    s.follower.tau[j] = 0.01f * static_cast<float>(j);
    s.leader.theta[j] = -s.follower.theta[j];
  }
  return s;
}

TEST(Telemetry, MessageRoundTripsWithinTheUnits) {
  for (const bool leader : {false, true}) {
    const TelemetrySample s = sample(leader);
    std::array<std::uint8_t, kTelemetryWithLeaderBytes> buf{};
    const std::size_t n = encode_telemetry(s, buf);
    EXPECT_EQ(n, leader ? kTelemetryWithLeaderBytes : kTelemetryMessageBytes);
    const auto d = decode_telemetry(std::span<const std::uint8_t>(buf.data(), n));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->sequence, 300);
    for (std::size_t j = 0; j < kJointCount; ++j) {
      EXPECT_NEAR(d->follower.theta[j], s.follower.theta[j], 0.5f * kThetaPerUnit_rad);
      EXPECT_NEAR(d->follower.omega[j], s.follower.omega[j], 0.5f * kOmegaPerUnit_rad_s);
      if (leader) {
        EXPECT_NEAR(d->leader.theta[j], s.leader.theta[j], 0.5f * kThetaPerUnit_rad);
      }
    }
  }
  EXPECT_EQ(quantise(NAN, kTauPerUnit_Nm), kNotFinite);
  EXPECT_TRUE(std::isnan(dequantise(kNotFinite, kTauPerUnit_Nm)));
  EXPECT_EQ(quantise(1e9f, kTauPerUnit_Nm), 32767);
}

TEST(Telemetry, CanFramesJoinIntoSamplesAndALostFrameIsCounted) {
  CanTelemetryAssembler assembler;
  int complete = 0;
  for (std::uint16_t seq = 0; seq < 300; ++seq) {
    TelemetrySample s = sample(seq % 2 == 0);
    s.sequence = seq;
    for (std::uint32_t k = 0; k < can_telemetry_frames(s.has_leader); ++k) {
      if (seq == 100 && k == 3) continue;
      if (const auto got = assembler.on_frame(can_telemetry_frame(s, k))) {
        ++complete;
        EXPECT_EQ(got->sequence, seq);
        EXPECT_NEAR(got->follower.omega[5], s.follower.omega[5], 1e-3f);
      }
    }
  }
  EXPECT_EQ(complete, 299);
  EXPECT_EQ(assembler.incomplete(), 1u);
}

TEST(Telemetry, BusLoadOfFullRateFollowerTelemetry) {
  // 8 frames of 111 bits (8 data bytes, no stuffing) at 500 Hz on 1 Mbit/s: 44.4 %; with
  // the worst-case stuffing (135 bits) 54.0 %. With the leader too it would be 88.8 %.
  EXPECT_EQ(can_frame_bits(8), 111u);
  EXPECT_EQ(can_frame_bits_worst_stuffing(8), 135u);
  EXPECT_EQ(can_telemetry_load_permille(false, 500, 1'000'000, false), 444u);
  EXPECT_EQ(can_telemetry_load_permille(false, 500, 1'000'000, true), 540u);
  EXPECT_EQ(can_telemetry_load_permille(true, 500, 1'000'000, false), 888u);
}

}  // namespace
}  // namespace turner::wire

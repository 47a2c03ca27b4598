// The numbers both ends of the link agree on: protocol versions, packet sizes, upload chunk
// sizes per transport and the CAN identifiers. A packet is [sequence u8][message]; serial
// frames add a CRC-32 and COBS (serial_frame.hpp), CAN carries packets in ISO-TP
// (isotp.hpp) and telemetry in single frames (telemetry.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace turner::wire {

// A host offers a range in hello and the device picks the highest both know, or refuses with
// version_unsupported. Version 2 grew the status reply (joint fault, bus cycle); version 3 grew
// it again (replies dropped) and made upload_begin announce the blob's own CRC. An older status
// no longer decodes, so older versions are not offered any more.
inline constexpr std::uint8_t kProtocolVersion = 3;
inline constexpr std::uint8_t kOldestProtocolVersion = 3;

// Upload chunks: 1 KiB on serial (a frame error costs one resend of 1 KiB), 2 KiB on CAN
// (ISO-TP's 12-bit length allows 4095; 2 KiB keeps a lost PDU cheap at 87 % efficiency).
inline constexpr std::size_t kSerialChunkBytes = 1024;
inline constexpr std::size_t kCanChunkBytes = 2048;
// [sequence][type][offset u32][chunk]: the largest packet either transport carries.
inline constexpr std::size_t kChunkHeaderBytes = 1 + 1 + 4;
inline constexpr std::size_t kMaxPacketBytes = kChunkHeaderBytes + kCanChunkBytes;

// 11-bit CAN identifiers. Telemetry has the higher priority (lower identifier) so that an
// upload cannot delay it; one identifier per arm and joint (telemetry.hpp).
inline constexpr std::uint32_t kCanTelemetryBaseId = 0x100;
inline constexpr std::uint32_t kCanHostToDeviceId = 0x701;
inline constexpr std::uint32_t kCanDeviceToHostId = 0x702;

}  // namespace turner::wire

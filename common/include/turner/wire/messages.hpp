// The messages of the device protocol, version 3 (2 added the joint fault and the bus cycle
// to the status, 3 the replies dropped and the blob's own CRC in upload_begin). Every request
// packet from the host, one holding a sequence number alone included, gets exactly one reply
// packet carrying the request's sequence number: its own reply type, ack, or error. Telemetry
// flows from the device unasked (telemetry.hpp).
//
//   hello          oldest, newest version the host speaks      → hello_reply
//   status         —                                          → status_reply
//   set_mode       mode                                       → ack | error
//   set_task       x, y [m], T [s] (the commands of Sec. V-A)  → ack | error
//   set_telemetry  decimation (0 off, n: every n-th tick)     → ack | error
//   heartbeat      — (keeps the link alive in autonomous)     → ack | error
//   upload_begin   size, the blob's own CRC (upload_crc)      → chunk_ack(0) | error
//   upload_chunk   offset, bytes                              → chunk_ack(next offset) | error
//   upload_commit  — (check, commit, activate)                → commit_reply | error
//
// Every field little-endian; floats IEEE 754 single.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "turner/wire/device_error.hpp"
#include "turner/wire/joint_fault.hpp"
#include "turner/wire/mode.hpp"
#include "turner/wire/protocol.hpp"

namespace turner::wire {

enum class MessageType : std::uint8_t {
  hello = 0x01,
  status = 0x02,
  set_mode = 0x03,
  set_task = 0x04,
  set_telemetry = 0x05,
  heartbeat = 0x06,
  upload_begin = 0x10,
  upload_chunk = 0x11,
  upload_commit = 0x12,
  hello_reply = 0x81,
  status_reply = 0x82,
  ack = 0x83,
  chunk_ack = 0x91,
  commit_reply = 0x92,
  telemetry = 0xC0,
  error = 0xE0,
};

enum class DeviceKind : std::uint8_t { sil = 1, cortex_m4f = 2, cortex_m7 = 3 };
const char* device_kind_name(DeviceKind k);

struct Hello {
  std::uint8_t oldest = kOldestProtocolVersion;
  std::uint8_t newest = kProtocolVersion;
};

struct HelloReply {
  std::uint8_t version = 0;
  DeviceKind kind = DeviceKind::sil;
  std::uint16_t max_chunk = 0;      // the largest upload chunk this transport takes
  std::uint32_t slot_capacity = 0;  // the largest blob a slot holds [bytes]
  std::uint16_t max_layers = 0;     // the engine's capacity
  std::uint16_t max_units = 0;
};

// The model a slot holds, as the device identifies it: the blob's own CRC-32 is its identity.
struct ModelIdentity {
  bool present = false;
  bool confirmed = false;  // passed its self-test on this device
  std::uint8_t slot = 0;
  std::uint32_t generation = 0;  // increases with every commit
  std::uint32_t crc = 0;
  std::uint32_t bytes = 0;
  std::uint16_t layers = 0;
  std::uint16_t units = 0;
  float self_test_error = 0.0f;  // max error of its last self-test, normalised units
};

struct TaskCommand {
  float x_m = 0.0f;
  float y_m = 0.0f;
  float completion_time_s = 0.0f;  // T
};

struct Status {
  Mode mode = Mode::idle;
  SafeReason safe_reason = SafeReason::none;
  ModelIdentity model;
  bool task_set = false;
  TaskCommand task;
  std::uint32_t ticks = 0;
  std::uint32_t overruns = 0;       // ticks that missed their deadline
  std::uint32_t worst_tick_us = 0;  // longest tick so far
  std::uint16_t decimation = 0;
  std::uint32_t telemetry_sent = 0;
  std::uint32_t telemetry_dropped = 0;  // samples the link could not take
  std::uint32_t link_errors = 0;        // frames dropped by CRC, stuffing or ISO-TP
  std::uint32_t upload_received = 0;    // bytes of the upload in progress
  std::uint32_t rollbacks = 0;          // models that failed probation and were replaced
  JointFault joint_fault;               // the servo fault behind SAFE, or the current one
  std::uint32_t bus_cycle_us = 0;       // the joint bus's worst cycle; 0 for buses without one
  std::uint32_t bus_cycle_mean_us = 0;  // and its mean
  std::uint32_t replies_dropped = 0;    // replies the link had no room for before the next request
};

struct UploadBegin {
  std::uint32_t size = 0;
  std::uint32_t crc = 0;  // upload_crc(blob)
};

// A model blob ends with its own CRC-32 over the bytes before it (nn/model_blob_layout.hpp).
inline constexpr std::size_t kBlobCrcBytes = 4;

// The CRC an upload_begin announces: the CRC-32 of the blob's bytes before its last
// kBlobCrcBytes, which an intact blob stores there; the model's identity once it is active
// (ModelIdentity::crc).
std::uint32_t upload_crc(std::span<const std::uint8_t> blob);

struct UploadChunk {
  std::uint32_t offset = 0;
  std::span<const std::uint8_t> bytes;
};

struct CommitReply {
  ModelIdentity active;
};

// Builders: the message's length, 0 when out is too small.
std::size_t encode(const Hello& m, std::span<std::uint8_t> out);
std::size_t encode(const HelloReply& m, std::span<std::uint8_t> out);
std::size_t encode(const Status& m, std::span<std::uint8_t> out);
std::size_t encode(const UploadBegin& m, std::span<std::uint8_t> out);
std::size_t encode(const UploadChunk& m, std::span<std::uint8_t> out);
std::size_t encode(const CommitReply& m, std::span<std::uint8_t> out);
std::size_t encode(const DeviceError& m, std::span<std::uint8_t> out);
std::size_t encode_set_mode(Mode mode, std::span<std::uint8_t> out);
std::size_t encode_set_task(const TaskCommand& task, std::span<std::uint8_t> out);
std::size_t encode_set_telemetry(std::uint16_t decimation, std::span<std::uint8_t> out);
std::size_t encode_chunk_ack(std::uint32_t next_offset, std::span<std::uint8_t> out);
// A message of its type alone: status, heartbeat, upload_commit, ack.
std::size_t encode_bare(MessageType type, std::span<std::uint8_t> out);

// Readers: nothing unless message is exactly that type with exactly its length.
std::optional<MessageType> message_type(std::span<const std::uint8_t> message);
std::optional<Hello> decode_hello(std::span<const std::uint8_t> message);
std::optional<HelloReply> decode_hello_reply(std::span<const std::uint8_t> message);
std::optional<Status> decode_status(std::span<const std::uint8_t> message);
std::optional<UploadBegin> decode_upload_begin(std::span<const std::uint8_t> message);
std::optional<UploadChunk> decode_upload_chunk(std::span<const std::uint8_t> message);
std::optional<CommitReply> decode_commit_reply(std::span<const std::uint8_t> message);
std::optional<DeviceError> decode_error(std::span<const std::uint8_t> message);
std::optional<Mode> decode_set_mode(std::span<const std::uint8_t> message);
std::optional<TaskCommand> decode_set_task(std::span<const std::uint8_t> message);
std::optional<std::uint16_t> decode_set_telemetry(std::span<const std::uint8_t> message);
std::optional<std::uint32_t> decode_chunk_ack(std::span<const std::uint8_t> message);

}  // namespace turner::wire

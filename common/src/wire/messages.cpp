#include "turner/wire/messages.hpp"

#include "turner/codec/crc32.hpp"
#include "turner/wire/byte_io.hpp"

namespace turner::wire {
namespace {

std::size_t finish(const ByteWriter& w) { return w.ok() ? w.size() : 0; }

ByteWriter start(MessageType type, std::span<std::uint8_t> out) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(type));
  return w;
}

// A reader past the type byte, when the message has that type.
std::optional<ByteReader> open(MessageType type, std::span<const std::uint8_t> message) {
  if (message.empty() || message[0] != static_cast<std::uint8_t>(type)) return std::nullopt;
  return ByteReader(message.subspan(1));
}

void put(ByteWriter& w, const ModelIdentity& m) {
  w.u8(static_cast<std::uint8_t>((m.present ? 1 : 0) | (m.confirmed ? 2 : 0))).u8(m.slot).u32(m.generation);
  w.u32(m.crc).u32(m.bytes).u16(m.layers).u16(m.units).f32(m.self_test_error);
}

ModelIdentity get_identity(ByteReader& r) {
  ModelIdentity m;
  const std::uint8_t flags = r.u8();
  m.present = (flags & 1) != 0;
  m.confirmed = (flags & 2) != 0;
  m.slot = r.u8();
  m.generation = r.u32();
  m.crc = r.u32();
  m.bytes = r.u32();
  m.layers = r.u16();
  m.units = r.u16();
  m.self_test_error = r.f32();
  return m;
}

bool valid_mode(std::uint8_t m) { return m <= static_cast<std::uint8_t>(Mode::safe); }

}  // namespace

const char* device_kind_name(DeviceKind k) {
  switch (k) {
    case DeviceKind::sil: return "SIL (host process)";
    case DeviceKind::cortex_m4f: return "Cortex-M4F";
    case DeviceKind::cortex_m7: return "Cortex-M7";
  }
  return "unknown";
}

std::size_t encode(const Hello& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::hello, out);
  w.u8(m.oldest).u8(m.newest);
  return finish(w);
}

std::size_t encode(const HelloReply& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::hello_reply, out);
  w.u8(m.version).u8(static_cast<std::uint8_t>(m.kind)).u16(m.max_chunk).u32(m.slot_capacity);
  w.u16(m.max_layers).u16(m.max_units);
  return finish(w);
}

std::size_t encode(const Status& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::status_reply, out);
  w.u8(static_cast<std::uint8_t>(m.mode)).u8(static_cast<std::uint8_t>(m.safe_reason));
  put(w, m.model);
  w.u8(m.task_set ? 1 : 0).f32(m.task.x_m).f32(m.task.y_m).f32(m.task.completion_time_s);
  w.u32(m.ticks).u32(m.overruns).u32(m.worst_tick_us).u16(m.decimation);
  w.u32(m.telemetry_sent).u32(m.telemetry_dropped).u32(m.link_errors).u32(m.upload_received).u32(m.rollbacks);
  const JointFault& f = m.joint_fault;
  w.u8(static_cast<std::uint8_t>(f.kind))
      .u8(f.arm)
      .u8(f.joint)
      .u8(f.servo_id)
      .u8(f.code)
      .u32(m.bus_cycle_us)
      .u32(m.bus_cycle_mean_us)
      .u32(m.replies_dropped);
  return finish(w);
}

std::uint32_t upload_crc(std::span<const std::uint8_t> blob) {
  return codec::crc32(blob.first(blob.size() > kBlobCrcBytes ? blob.size() - kBlobCrcBytes : 0));
}

std::size_t encode(const UploadBegin& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::upload_begin, out);
  w.u32(m.size).u32(m.crc);
  return finish(w);
}

std::size_t encode(const UploadChunk& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::upload_chunk, out);
  w.u32(m.offset).bytes(m.bytes);
  return finish(w);
}

std::size_t encode(const CommitReply& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::commit_reply, out);
  put(w, m.active);
  return finish(w);
}

std::size_t encode(const DeviceError& m, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::error, out);
  w.u8(static_cast<std::uint8_t>(m.code)).u32(m.a).u32(m.b);
  w.u8(static_cast<std::uint8_t>(m.blob.field)).u8(static_cast<std::uint8_t>(m.blob.problem));
  w.u32(m.blob.layer).u32(m.blob.index);
  w.u32(static_cast<std::uint32_t>(m.blob.found)).u32(static_cast<std::uint32_t>(m.blob.expected));
  w.u32(static_cast<std::uint32_t>(m.blob.lower));
  return finish(w);
}

std::size_t encode_set_mode(Mode mode, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::set_mode, out);
  w.u8(static_cast<std::uint8_t>(mode));
  return finish(w);
}

std::size_t encode_set_task(const TaskCommand& task, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::set_task, out);
  w.f32(task.x_m).f32(task.y_m).f32(task.completion_time_s);
  return finish(w);
}

std::size_t encode_set_telemetry(std::uint16_t decimation, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::set_telemetry, out);
  w.u16(decimation);
  return finish(w);
}

std::size_t encode_chunk_ack(std::uint32_t next_offset, std::span<std::uint8_t> out) {
  ByteWriter w = start(MessageType::chunk_ack, out);
  w.u32(next_offset);
  return finish(w);
}

std::size_t encode_bare(MessageType type, std::span<std::uint8_t> out) { return finish(start(type, out)); }

std::optional<MessageType> message_type(std::span<const std::uint8_t> message) {
  if (message.empty()) return std::nullopt;
  return static_cast<MessageType>(message[0]);
}

std::optional<Hello> decode_hello(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::hello, message);
  if (!r) return std::nullopt;
  Hello m;
  m.oldest = r->u8();
  m.newest = r->u8();
  if (!r->exhausted()) return std::nullopt;
  return m;
}

std::optional<HelloReply> decode_hello_reply(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::hello_reply, message);
  if (!r) return std::nullopt;
  HelloReply m;
  m.version = r->u8();
  m.kind = static_cast<DeviceKind>(r->u8());
  m.max_chunk = r->u16();
  m.slot_capacity = r->u32();
  m.max_layers = r->u16();
  m.max_units = r->u16();
  if (!r->exhausted()) return std::nullopt;
  return m;
}

std::optional<Status> decode_status(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::status_reply, message);
  if (!r) return std::nullopt;
  Status m;
  const std::uint8_t mode = r->u8();
  m.safe_reason = static_cast<SafeReason>(r->u8());
  m.model = get_identity(*r);
  m.task_set = r->u8() != 0;
  m.task.x_m = r->f32();
  m.task.y_m = r->f32();
  m.task.completion_time_s = r->f32();
  m.ticks = r->u32();
  m.overruns = r->u32();
  m.worst_tick_us = r->u32();
  m.decimation = r->u16();
  m.telemetry_sent = r->u32();
  m.telemetry_dropped = r->u32();
  m.link_errors = r->u32();
  m.upload_received = r->u32();
  m.rollbacks = r->u32();
  const std::uint8_t fault_kind = r->u8();
  m.joint_fault.kind = static_cast<JointFaultKind>(fault_kind);
  m.joint_fault.arm = r->u8();
  m.joint_fault.joint = r->u8();
  m.joint_fault.servo_id = r->u8();
  m.joint_fault.code = r->u8();
  m.bus_cycle_us = r->u32();
  m.bus_cycle_mean_us = r->u32();
  m.replies_dropped = r->u32();
  if (!r->exhausted() || !valid_mode(mode) || fault_kind > static_cast<std::uint8_t>(JointFaultKind::setup_refused)) {
    return std::nullopt;
  }
  m.mode = static_cast<Mode>(mode);
  return m;
}

std::optional<UploadBegin> decode_upload_begin(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::upload_begin, message);
  if (!r) return std::nullopt;
  UploadBegin m;
  m.size = r->u32();
  m.crc = r->u32();
  if (!r->exhausted()) return std::nullopt;
  return m;
}

std::optional<UploadChunk> decode_upload_chunk(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::upload_chunk, message);
  if (!r) return std::nullopt;
  UploadChunk m;
  m.offset = r->u32();
  m.bytes = r->rest();
  if (!r->ok() || m.bytes.empty()) return std::nullopt;
  return m;
}

std::optional<CommitReply> decode_commit_reply(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::commit_reply, message);
  if (!r) return std::nullopt;
  CommitReply m;
  m.active = get_identity(*r);
  if (!r->exhausted()) return std::nullopt;
  return m;
}

std::optional<DeviceError> decode_error(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::error, message);
  if (!r) return std::nullopt;
  DeviceError m;
  m.code = static_cast<ErrorCode>(r->u8());
  m.a = r->u32();
  m.b = r->u32();
  m.blob.field = static_cast<nn::blob::Field>(r->u8());
  m.blob.problem = static_cast<nn::blob::Problem>(r->u8());
  m.blob.layer = r->u32();
  m.blob.index = r->u32();
  m.blob.found = static_cast<std::int32_t>(r->u32());
  m.blob.expected = static_cast<std::int32_t>(r->u32());
  m.blob.lower = static_cast<std::int32_t>(r->u32());
  if (!r->exhausted()) return std::nullopt;
  return m;
}

std::optional<Mode> decode_set_mode(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::set_mode, message);
  if (!r) return std::nullopt;
  const std::uint8_t mode = r->u8();
  if (!r->exhausted() || !valid_mode(mode)) return std::nullopt;
  return static_cast<Mode>(mode);
}

std::optional<TaskCommand> decode_set_task(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::set_task, message);
  if (!r) return std::nullopt;
  TaskCommand m;
  m.x_m = r->f32();
  m.y_m = r->f32();
  m.completion_time_s = r->f32();
  if (!r->exhausted()) return std::nullopt;
  return m;
}

std::optional<std::uint16_t> decode_set_telemetry(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::set_telemetry, message);
  if (!r) return std::nullopt;
  const std::uint16_t d = r->u16();
  if (!r->exhausted()) return std::nullopt;
  return d;
}

std::optional<std::uint32_t> decode_chunk_ack(std::span<const std::uint8_t> message) {
  auto r = open(MessageType::chunk_ack, message);
  if (!r) return std::nullopt;
  const std::uint32_t next = r->u32();
  if (!r->exhausted()) return std::nullopt;
  return next;
}

}  // namespace turner::wire

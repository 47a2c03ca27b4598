#include "turner/link/device_client.hpp"

#include <array>
#include <random>

namespace turner::link {
namespace {

std::string describe(const wire::DeviceError& e) {
  std::array<char, 320> text{};
  wire::describe(e, text);
  return text.data();
}

}  // namespace

DeviceClient::DeviceClient(HostTransport& transport)
    : transport_(transport), sequence_(static_cast<std::uint8_t>(std::random_device{}())) {}

std::vector<std::uint8_t> DeviceClient::request(std::span<const std::uint8_t> message, const char* what,
                                                std::chrono::milliseconds timeout, int tries) {
  ++sequence_;
  std::vector<std::uint8_t> packet(message.size() + 1);
  packet[0] = sequence_;
  std::copy(message.begin(), message.end(), packet.begin() + 1);
  for (int attempt = 0; attempt < tries; ++attempt) {
    if (attempt > 0) ++resends_;
    transport_.send(packet);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() < 0) break;
      const auto reply = transport_.receive(left);
      if (!reply) break;
      // A late answer to an earlier request (one that was resent) is not this one's.
      if (reply->size() < 2 || (*reply)[0] != sequence_) continue;
      std::vector<std::uint8_t> body(reply->begin() + 1, reply->end());
      if (const auto e = wire::decode_error(body)) {
        throw DeviceRefused(std::string("the device refused ") + what + ": " + describe(*e), *e);
      }
      return body;
    }
  }
  throw std::runtime_error("no reply from the device on " + transport_.name() + " to " + what + " after " +
                           std::to_string(tries) + " tries: is the device running and is this its link?");
}

template <typename Encode>
std::vector<std::uint8_t> DeviceClient::ask(const char* what, Encode encode, std::chrono::milliseconds timeout) {
  std::vector<std::uint8_t> m(wire::kMaxPacketBytes);
  m.resize(encode(std::span<std::uint8_t>(m)));
  return request(m, what, timeout);
}

wire::HelloReply DeviceClient::hello() {
  const auto reply = ask("hello", [](auto out) { return wire::encode(wire::Hello{}, out); });
  const auto h = wire::decode_hello_reply(reply);
  if (!h)
    throw std::runtime_error("the device on " + transport_.name() +
                             " answered hello with something else: is it a turner device?");
  hello_ = *h;
  return *h;
}

wire::Status DeviceClient::status() {
  const auto s = wire::decode_status(
      ask("the status request", [](auto out) { return wire::encode_bare(wire::MessageType::status, out); }));
  if (!s) throw std::runtime_error("malformed status reply: the tool and the firmware disagree on the protocol");
  return *s;
}

void DeviceClient::set_mode(wire::Mode mode) {
  ask("the mode change", [mode](auto out) { return wire::encode_set_mode(mode, out); });
}

void DeviceClient::set_task(const wire::TaskCommand& task) {
  ask("the task command", [&task](auto out) { return wire::encode_set_task(task, out); });
}

void DeviceClient::set_telemetry(std::uint16_t decimation) {
  ask("the telemetry setting", [decimation](auto out) { return wire::encode_set_telemetry(decimation, out); });
}

void DeviceClient::heartbeat() {
  ask("the heartbeat", [](auto out) { return wire::encode_bare(wire::MessageType::heartbeat, out); });
}

FlashReport DeviceClient::flash(std::span<const std::uint8_t> blob,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!hello_) hello();
  if (blob.size() > hello_->slot_capacity) {
    throw std::runtime_error("the model is " + std::to_string(blob.size()) + " bytes, the device's slots hold " +
                             std::to_string(hello_->slot_capacity) + ": train a smaller model");
  }
  const std::size_t chunk = std::min<std::size_t>(hello_->max_chunk, transport_.chunk_bytes());
  const WireCounters before = transport_.counters();
  const int resends_before = resends_;
  const auto started = std::chrono::steady_clock::now();
  const wire::UploadBegin begin{static_cast<std::uint32_t>(blob.size()), wire::upload_crc(blob)};
  ask("the upload", [&](auto out) { return wire::encode(begin, out); });
  for (std::size_t at = 0; at < blob.size(); at += chunk) {
    const wire::UploadChunk c{static_cast<std::uint32_t>(at), blob.subspan(at, std::min(chunk, blob.size() - at))};
    // A chunk takes 0.1 s to cross QEMU's one-byte UART buffer; waiting a second avoids
    // resending what is merely slow.
    const auto next = wire::decode_chunk_ack(ask(
        "an upload chunk", [&](auto out) { return wire::encode(c, out); }, std::chrono::milliseconds(1000)));
    if (next != at + c.bytes.size()) throw std::runtime_error("the device acknowledged the wrong chunk: flash again");
    progress(at + c.bytes.size(), blob.size());
  }
  FlashReport report;
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const WireCounters after = transport_.counters();
  report.payload_bytes = blob.size();
  report.wire_bytes_out = after.wire_bytes_out - before.wire_bytes_out;
  report.wire_bytes_in = after.wire_bytes_in - before.wire_bytes_in;
  report.frames_out = after.frames_out - before.frames_out;
  // The device checks the blob and runs its self-test twice (check, then probation).
  const auto reply = ask(
      "the model", [](auto out) { return wire::encode_bare(wire::MessageType::upload_commit, out); },
      std::chrono::milliseconds(20000));
  const auto committed = wire::decode_commit_reply(reply);
  if (!committed)
    throw std::runtime_error("malformed commit reply: the tool and the firmware disagree on the protocol");
  report.active = committed->active;
  report.resends = resends_ - resends_before;
  return report;
}

}  // namespace turner::link

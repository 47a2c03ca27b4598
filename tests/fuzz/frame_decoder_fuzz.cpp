// libFuzzer target: everything the device parses from the link. The input is fed as a
// serial byte stream (frame decoder, then every message decoder on what passes), and the
// same bytes as CAN frames into the ISO-TP channel and the telemetry assembler. COBS must
// give back what it was given.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include "turner/wire/cobs.hpp"
#include "turner/wire/isotp.hpp"
#include "turner/wire/messages.hpp"
#include "turner/wire/serial_frame.hpp"
#include "turner/wire/telemetry.hpp"

namespace {

using namespace turner::wire;

void decode_every_way(std::span<const std::uint8_t> message) {
  (void)decode_hello(message);
  (void)decode_hello_reply(message);
  (void)decode_status(message);
  (void)decode_upload_begin(message);
  (void)decode_upload_chunk(message);
  (void)decode_commit_reply(message);
  (void)decode_set_mode(message);
  (void)decode_set_task(message);
  (void)decode_set_telemetry(message);
  (void)decode_chunk_ack(message);
  (void)decode_telemetry(message);
  if (const auto e = decode_error(message)) {
    char text[256];
    describe(*e, text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);

  static std::uint8_t frame_buffer[kMaxSerialFrameBytes];
  SerialFrameDecoder decoder(frame_buffer);
  for (const std::uint8_t b : input) {
    const auto r = decoder.push(b);
    if (r.packet.size() >= 2) decode_every_way(r.packet.subspan(1));
  }

  std::vector<std::uint8_t> encoded(cobs_max_encoded(size));
  const auto n = cobs_encode(input, encoded);
  if (!n) std::abort();
  std::vector<std::uint8_t> decoded(size + 1);
  const auto m = cobs_decode(std::span<const std::uint8_t>(encoded.data(), *n), decoded);
  if (!m || *m != size || std::memcmp(decoded.data(), data, size) != 0) std::abort();

  static std::uint8_t rx[kMaxPacketBytes], tx[256];
  IsoTpChannel channel(kCanDeviceToHostId, kCanHostToDeviceId, rx, tx);
  CanTelemetryAssembler assembler;
  std::uint32_t now = 0;
  for (std::size_t at = 0; at + 2 <= size; at += 10) {
    CanFrame f;
    f.id = (data[at] & 1) != 0 ? kCanHostToDeviceId : kCanTelemetryBaseId + (data[at] >> 4);
    f.dlc = static_cast<std::uint8_t>(data[at + 1] % 9);
    for (std::size_t k = 0; k < 8 && at + 2 + k < size; ++k) f.data[k] = data[at + 2 + k];
    now += data[at + 1] >> 3;
    if (channel.on_frame(f, now) == IsoTpEvent::packet_ready && channel.packet().size() >= 2) {
      decode_every_way(channel.packet().subspan(1));
    }
    while (const auto out = channel.next_frame(now)) channel.frame_sent(now);
    channel.poll(now);
    (void)assembler.on_frame(f);
  }
  return 0;
}

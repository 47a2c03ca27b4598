#include "turner/wire/device_error.hpp"

#include <cstring>

#include "turner/text/text_buffer.hpp"
#include "turner/wire/mode.hpp"

namespace turner::wire {
namespace {

float as_float(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

const char* mode_of(std::uint32_t m) { return m <= 3 ? mode_name(static_cast<Mode>(m)) : "unknown"; }

}  // namespace

std::size_t describe(const DeviceError& e, std::span<char> out) {
  if (out.empty()) return 0;
  if (e.code == ErrorCode::blob_refused) return nn::blob::describe(e.blob, out);
  text::TextSink t(out.first(out.size() - 1));
  switch (e.code) {
    case ErrorCode::unknown_message:
      t.append("the device does not know message type 0x")
          .append_hex32(e.a)
          .append(": update the firmware or the tool");
      break;
    case ErrorCode::malformed:
      if (e.b == 0) {
        t.append("the device got a packet with a sequence number and no message: send a message after it");
        break;
      }
      t.append("the device got a malformed message (type 0x").append_hex32(e.a).append(", ").append_uint(e.b);
      t.append(" bytes): the tool and firmware disagree on the protocol; update one of them");
      break;
    case ErrorCode::version_unsupported:
      // The device names the two ends of the gap: the host's newest and its own oldest when the
      // host is the older one, the host's oldest and its own newest when the device is.
      if (e.a < e.b) {
        t.append("protocol version mismatch (tool up to ").append_uint(e.a).append(", device from ").append_uint(e.b);
        t.append("): update the tool");
      } else {
        t.append("protocol version mismatch (tool from ").append_uint(e.a).append(", device up to ").append_uint(e.b);
        t.append("): update the firmware");
      }
      break;
    case ErrorCode::mode_refused:
      t.append("cannot go from ").append(mode_of(e.a)).append(" to ").append(mode_of(e.b));
      t.append(": teleop and autonomous start from idle");
      break;
    case ErrorCode::safe_latched:
      t.append("the device is latched in SAFE (").append(safe_reason_text(static_cast<SafeReason>(e.a)));
      t.append("): check the robot, then send 'turner mode idle'");
      break;
    case ErrorCode::no_model: t.append("no confirmed model is active: flash one with 'turner flash MODEL'"); break;
    case ErrorCode::no_task: t.append("no task command: give --x, --y and --T"); break;
    case ErrorCode::bad_task:
      t.append("task value ").append(e.a == 0 ? "x" : e.a == 1 ? "y" : "T");
      t.append(" is not finite or out of range: x and y within 1 m, 0 < T <= 60 s");
      break;
    case ErrorCode::not_idle:
      t.append("the device is in ")
          .append(mode_of(e.a))
          .append(": a model is committed only in idle; send 'turner mode idle'");
      break;
    case ErrorCode::upload_too_large:
      if (e.a == 0) {
        t.append(
            "the upload is empty (0 bytes), not a model: flash the file that 'turner train' or 'turner quantize' "
            "wrote");
        break;
      }
      t.append("the model is ").append_uint(e.a).append(" bytes, the device's slots hold ").append_uint(e.b);
      t.append(": train a smaller model");
      break;
    case ErrorCode::no_upload:
      t.append("no upload in progress (the device restarted or another upload replaced it): flash again");
      break;
    case ErrorCode::chunk_out_of_order:
      t.append("upload chunk at offset ").append_uint(e.a).append(" arrived, ").append_uint(e.b);
      t.append(" was expected (frames lost or reordered): flash again");
      break;
    case ErrorCode::chunk_beyond_end:
      t.append("upload chunk ends at ").append_uint(e.a).append(", past the announced size ").append_uint(e.b);
      t.append(": flash again");
      break;
    case ErrorCode::upload_incomplete:
      t.append("commit after ")
          .append_uint(e.a)
          .append(" of ")
          .append_uint(e.b)
          .append(" bytes (upload truncated): flash again");
      break;
    case ErrorCode::transfer_crc:
      t.append("the upload arrived damaged (CRC-32 ").append_hex32(e.a).append(", announced ").append_hex32(e.b);
      t.append("): flash again; if it persists, check the link");
      break;
    case ErrorCode::wrong_shape:
      t.append("the device cannot run a ").append_uint(e.a).append(" x ").append_uint(e.b);
      t.append(" model of this scheme: quantise it (int8) and keep it within the device's capacity");
      break;
    case ErrorCode::self_test_failed:
      t.append("the model failed its self-test on the device (max error ").append_fixed(as_float(e.a), 4);
      t.append(", tolerance ")
          .append_fixed(as_float(e.b), 4)
          .append("): the blob does not compute what it was exported with");
      break;
    case ErrorCode::storage_failed:
      t.append("the device's model storage refused a write at offset ").append_uint(e.a);
      t.append(": the flash may be worn; the previous model stays active");
      break;
    case ErrorCode::bad_decimation:
      t.append("telemetry decimation ").append_uint(e.a).append(" is not allowed: 0 (off) or 1 to 500");
      break;
    case ErrorCode::chunk_too_large:
      t.append("an upload chunk of ").append_uint(e.a).append(" bytes is larger than the ").append_uint(e.b);
      t.append(" this link takes: send chunks of at most hello's max_chunk");
      break;
    case ErrorCode::blob_refused: break;
  }
  const std::size_t n = t.view().size();
  out[n] = '\0';
  return n;
}

}  // namespace turner::wire

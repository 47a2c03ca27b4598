// Why the device refused a request, as a value on the wire and as a sentence for the user:
// the host prints exactly what the device found, with the numbers involved.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "turner/nn/blob_error.hpp"

namespace turner::wire {

enum class ErrorCode : std::uint8_t {
  unknown_message = 1,      // a = the type
  malformed = 2,            // a = the type, b = the length (0, 0: a sequence number alone)
  version_unsupported = 3,  // a, b = the host's and the device's nearest versions (a < b: the host's is older)
  mode_refused = 4,         // a = the current mode, b = the requested mode
  safe_latched = 5,         // a = the safe reason
  no_model = 6,             // autonomous needs a confirmed model
  no_task = 7,              // autonomous needs (x, y, T)
  bad_task = 8,             // a = which value (0 x, 1 y, 2 T)
  not_idle = 9,             // a = the current mode; uploads commit only in idle
  upload_too_large = 10,    // a = the size, b = the slot capacity
  no_upload = 11,           // a chunk or commit without a begin
  chunk_out_of_order = 12,  // a = the chunk's offset, b = the expected offset
  chunk_beyond_end = 13,    // a = the chunk's end, b = the upload size
  upload_incomplete = 14,   // a = bytes received, b = the upload size
  transfer_crc = 15,        // a = the CRC of what arrived, b = the CRC announced
  blob_refused = 16,        // blob = the parser's finding
  wrong_shape = 17,         // a = layers, b = units; beyond this device's engine or another scheme
  self_test_failed = 18,    // a, b = max error and tolerance as float bits
  storage_failed = 19,      // a = the offset
  bad_decimation = 20,      // a = the value
  chunk_too_large = 21,     // a = the chunk's bytes, b = the largest this link takes (hello's max_chunk)
};

struct DeviceError {
  ErrorCode code = ErrorCode::malformed;
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  nn::blob::Error blob{};  // code == blob_refused
};

// "<what is wrong> (<numbers>): <what to do>", NUL-terminated and truncated to fit; returns
// the characters written, without the NUL.
std::size_t describe(const DeviceError& error, std::span<char> out);

}  // namespace turner::wire

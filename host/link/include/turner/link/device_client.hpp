// The host's side of the device protocol (wire/messages.hpp) over any link: numbered
// requests, resent after a timeout with the same number (the device answers a resend from
// its last reply, so nothing runs twice), and replies matched by that number while telemetry
// keeps arriving. A refusal from the device becomes a DeviceRefused with the device's reason.
#pragma once

#include <chrono>
#include <functional>
#include <stdexcept>

#include "turner/link/host_transport.hpp"
#include "turner/wire/messages.hpp"

namespace turner::link {

class DeviceRefused : public std::runtime_error {
 public:
  DeviceRefused(const std::string& what, const wire::DeviceError& error) : std::runtime_error(what), error_(error) {}
  [[nodiscard]] const wire::DeviceError& error() const { return error_; }

 private:
  wire::DeviceError error_;
};

struct FlashReport {
  wire::ModelIdentity active;
  std::size_t payload_bytes = 0;
  std::uint64_t wire_bytes_out = 0;  // host → device during the upload
  std::uint64_t wire_bytes_in = 0;   // device → host (acknowledgements, and any telemetry)
  std::uint64_t frames_out = 0;      // CAN only
  double seconds = 0.0;
  int resends = 0;
};

class DeviceClient {
 public:
  explicit DeviceClient(HostTransport& transport);

  // Opens the session: the protocol version both speak; throws when there is none.
  wire::HelloReply hello();
  wire::Status status();
  void set_mode(wire::Mode mode);
  void set_task(const wire::TaskCommand& task);
  void set_telemetry(std::uint16_t decimation);
  void heartbeat();

  // Uploads, commits and activates a blob; progress(done, total) after each chunk.
  FlashReport flash(std::span<const std::uint8_t> blob, const std::function<void(std::size_t, std::size_t)>& progress);

  [[nodiscard]] HostTransport& transport() { return transport_; }

 private:
  // The reply message (without its sequence number); throws DeviceRefused on an error reply.
  std::vector<std::uint8_t> request(std::span<const std::uint8_t> message, const char* what,
                                    std::chrono::milliseconds timeout = std::chrono::milliseconds(300), int tries = 5);
  template <typename Encode>
  std::vector<std::uint8_t> ask(const char* what, Encode encode,
                                std::chrono::milliseconds timeout = std::chrono::milliseconds(300));

  HostTransport& transport_;
  std::uint8_t sequence_;
  int resends_ = 0;
  std::optional<wire::HelloReply> hello_;
};

}  // namespace turner::link

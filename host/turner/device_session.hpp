// What the device commands share: the link options, opening the link and the session
// (hello), and the one-line summaries of a model's identity and the device's state.
#pragma once

#include <memory>
#include <string>

#include "turner/link/device_client.hpp"
#include "turner/link/open_link.hpp"

namespace turner::cli {

struct DeviceSession {
  std::unique_ptr<link::HostTransport> transport;
  std::unique_ptr<link::DeviceClient> client;
  wire::HelloReply hello;
};

DeviceSession open_session(const link::LinkOptions& options);

std::string model_line(const wire::ModelIdentity& m);

}  // namespace turner::cli

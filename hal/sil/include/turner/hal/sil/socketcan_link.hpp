// The SIL device's CAN link: a raw SocketCAN socket on a (virtual) interface. A CanLink:
// non-blocking, frames as the bus carries them.
#pragma once

#include <string>

#include "turner/wire/can_frame.hpp"

namespace turner::hal::sil {

class SocketCanLink {
 public:
  // Throws std::runtime_error with what to check: no AF_CAN in the kernel, no such
  // interface, the interface down.
  explicit SocketCanLink(const std::string& interface);
  ~SocketCanLink();
  SocketCanLink(const SocketCanLink&) = delete;
  SocketCanLink& operator=(const SocketCanLink&) = delete;

  [[nodiscard]] int fd() const { return socket_; }

  bool receive(wire::CanFrame& frame);
  bool send(const wire::CanFrame& frame);

 private:
  int socket_ = -1;
};

}  // namespace turner::hal::sil

// A classic CAN controller (or a SocketCAN socket in the SIL). Calls never block.
#pragma once

#include <concepts>

#include "turner/wire/can_frame.hpp"

namespace turner::hal {

template <typename T>
concept CanLink = requires(T link, wire::CanFrame& in, const wire::CanFrame& out) {
  // The next received frame; false when none is waiting.
  { link.receive(in) } -> std::same_as<bool>;
  // Queues a frame for the bus; false when every transmit slot is full.
  { link.send(out) } -> std::same_as<bool>;
};

}  // namespace turner::hal

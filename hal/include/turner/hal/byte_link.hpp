// A byte stream to the host (a UART, a pseudo-terminal). Calls never block: they move what
// can be moved now and say how much that was.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

namespace turner::hal {

template <typename T>
concept ByteLink = requires(T link, std::span<std::uint8_t> in, std::span<const std::uint8_t> out) {
  // Bytes received since the last call, at most in.size(); 0 when none.
  { link.read(in) } -> std::same_as<std::size_t>;
  // Bytes of out taken for sending; fewer than out.size() when the transmitter is full.
  { link.write(out) } -> std::same_as<std::size_t>;
};

}  // namespace turner::hal

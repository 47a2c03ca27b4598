// How the application reaches the host, whatever carries the bytes: whole packets
// ([sequence][message]) in and out, telemetry samples out. Calls never block; each says
// whether it did the thing. serial_transport.hpp and can_transport.hpp implement it.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

#include "turner/wire/telemetry.hpp"

namespace turner::firmware {

template <typename T>
concept Transport = requires(T t, const T view, std::span<std::uint8_t> in, std::span<const std::uint8_t> packet,
                             const wire::TelemetrySample& sample, std::uint32_t now_ms) {
  // The next packet received, copied into in; 0 when none is complete.
  { t.receive(in, now_ms) } -> std::same_as<std::size_t>;
  // Queues a reply packet; false when there is no room now (try again later).
  { t.send(packet, now_ms) } -> std::same_as<bool>;
  // Queues a telemetry sample; false when it was dropped for lack of room.
  { t.send_telemetry(sample, now_ms) } -> std::same_as<bool>;
  // Moves queued bytes or frames to the link.
  t.flush(now_ms);
  // Frames dropped as damaged or malformed since start.
  { view.errors() } -> std::same_as<std::uint32_t>;
  // The largest upload chunk this transport carries.
  { view.max_chunk() } -> std::same_as<std::uint16_t>;
};

}  // namespace turner::firmware

// ISO 15765-2 (ISO-TP) over classic CAN, one channel between two identifiers: packets of up
// to 4095 bytes (and the 32-bit escape length for longer ones) cut into single, first and
// consecutive frames, with flow control from the receiver. Never blocks: received frames are
// pushed in, frames to send are pulled out, timeouts are judged against a millisecond clock
// the caller passes.
//
// The receiver grants the whole packet at once (block size 0, no separation time); the
// sender honours what the other side grants, block size and separation time included.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "turner/wire/can_frame.hpp"

namespace turner::wire {

// N_Bs and N_Cr of ISO 15765-2: how long a sender waits for flow control and a receiver
// for the next consecutive frame.
inline constexpr std::uint32_t kIsoTpTimeout_ms = 1000;

enum class IsoTpEvent : std::uint8_t {
  none,
  packet_ready,      // a whole packet arrived: take it with packet()
  sequence_error,    // a consecutive frame out of order: the packet was dropped
  overflow,          // a packet longer than the receive buffer: refused with flow control
  unexpected_frame,  // a consecutive frame with no packet open, or a malformed frame
  receive_timeout,   // the rest of a packet did not come
  send_refused,      // the other side answered a first frame with overflow
  send_timeout,      // no flow control came
};

struct IsoTpCounters {
  std::uint32_t packets_received = 0;
  std::uint32_t packets_sent = 0;
  std::uint32_t frames_received = 0;
  std::uint32_t frames_sent = 0;
  std::uint32_t errors = 0;
};

class IsoTpChannel {
 public:
  IsoTpChannel(std::uint32_t tx_id, std::uint32_t rx_id, std::span<std::uint8_t> rx_buffer,
               std::span<std::uint8_t> tx_buffer)
      : tx_id_(tx_id), rx_id_(rx_id), rx_(rx_buffer), tx_(tx_buffer) {}

  // A frame from the bus; frames of other identifiers are ignored.
  IsoTpEvent on_frame(const CanFrame& frame, std::uint32_t now_ms);

  // The packet that packet_ready announced, until the next on_frame.
  [[nodiscard]] std::span<const std::uint8_t> packet() const { return rx_.first(rx_size_); }

  // Starts sending a copy of packet; false while a packet is still being sent or when it
  // does not fit the transmit buffer.
  bool send(std::span<const std::uint8_t> packet);
  [[nodiscard]] bool sending() const { return tx_state_ != TxState::idle; }

  // The next frame to put on the bus now (flow control first), if any; the caller must send
  // it or call again with the same frame later (frame_sent tells the channel it went out).
  std::optional<CanFrame> next_frame(std::uint32_t now_ms);
  void frame_sent(std::uint32_t now_ms);
  // Timeouts of both directions.
  IsoTpEvent poll(std::uint32_t now_ms);

  [[nodiscard]] const IsoTpCounters& counters() const { return counters_; }

 private:
  enum class RxState : std::uint8_t { idle, receiving };
  enum class TxState : std::uint8_t { idle, first_pending, awaiting_flow_control, consecutive, single_pending };

  IsoTpEvent receive_flow_control(const CanFrame& frame, std::uint32_t now_ms);
  CanFrame frame_with(std::uint8_t dlc) const;

  std::uint32_t tx_id_;
  std::uint32_t rx_id_;
  std::span<std::uint8_t> rx_;
  std::span<std::uint8_t> tx_;

  RxState rx_state_ = RxState::idle;
  std::size_t rx_size_ = 0;
  std::size_t rx_expected_ = 0;
  std::uint8_t rx_sequence_ = 0;
  std::uint32_t rx_deadline_ms_ = 0;
  bool flow_control_pending_ = false;
  bool overflow_pending_ = false;

  TxState tx_state_ = TxState::idle;
  std::size_t tx_size_ = 0;
  std::size_t tx_at_ = 0;
  std::uint8_t tx_sequence_ = 0;
  std::uint8_t block_size_ = 0;
  std::uint8_t block_left_ = 0;
  std::uint32_t separation_ms_ = 0;
  std::uint32_t tx_deadline_ms_ = 0;
  std::uint32_t next_allowed_ms_ = 0;
  // What the last next_frame() handed out, so frame_sent() knows what went.
  enum class Pending : std::uint8_t { nothing, flow_control, overflow, data } pending_ = Pending::nothing;
  std::size_t pending_bytes_ = 0;

  IsoTpCounters counters_{};
};

}  // namespace turner::wire

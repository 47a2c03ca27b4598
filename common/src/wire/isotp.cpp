#include "turner/wire/isotp.hpp"

#include <algorithm>
#include <cstring>

namespace turner::wire {
namespace {

constexpr std::uint8_t kSingle = 0x0;
constexpr std::uint8_t kFirst = 0x1;
constexpr std::uint8_t kConsecutive = 0x2;
constexpr std::uint8_t kFlowControl = 0x3;
constexpr std::uint8_t kContinue = 0x0;
constexpr std::uint8_t kWait = 0x1;
constexpr std::uint8_t kOverflow = 0x2;
constexpr std::size_t kLargest12BitLength = 4095;

bool after(std::uint32_t now_ms, std::uint32_t deadline_ms) {
  return static_cast<std::int32_t>(now_ms - deadline_ms) > 0;
}

// STmin: 0–127 ms, or 100–900 µs (0xF1–0xF9), rounded up to the millisecond clock; other
// values are reserved and mean the longest, 127 ms.
std::uint32_t separation_ms(std::uint8_t st_min) {
  if (st_min <= 0x7F) return st_min;
  if (st_min >= 0xF1 && st_min <= 0xF9) return 1;
  return 0x7F;
}

}  // namespace

CanFrame IsoTpChannel::frame_with(std::uint8_t dlc) const {
  CanFrame f;
  f.id = tx_id_;
  f.dlc = dlc;
  return f;
}

IsoTpEvent IsoTpChannel::on_frame(const CanFrame& frame, std::uint32_t now_ms) {
  if (frame.id != rx_id_ || frame.dlc == 0 || frame.dlc > 8) return IsoTpEvent::none;
  ++counters_.frames_received;
  const std::uint8_t type = frame.data[0] >> 4;
  const auto malformed = [this] {
    ++counters_.errors;
    return IsoTpEvent::unexpected_frame;
  };
  switch (type) {
    case kSingle: {
      const std::size_t n = frame.data[0] & 0x0F;
      if (n == 0 || n > 7 || frame.dlc < n + 1) return malformed();
      // A new packet replaces one still arriving, as the standard has it.
      rx_state_ = RxState::idle;
      if (n > rx_.size()) {
        ++counters_.errors;
        return IsoTpEvent::overflow;
      }
      std::memcpy(rx_.data(), &frame.data[1], n);
      rx_size_ = n;
      ++counters_.packets_received;
      return IsoTpEvent::packet_ready;
    }
    case kFirst: {
      if (frame.dlc != 8) return malformed();
      std::size_t length = static_cast<std::size_t>((frame.data[0] & 0x0F) << 8 | frame.data[1]);
      std::size_t first_data = 2;
      if (length == 0) {
        length = static_cast<std::size_t>(frame.data[2]) << 24 | static_cast<std::size_t>(frame.data[3]) << 16 |
                 static_cast<std::size_t>(frame.data[4]) << 8 | frame.data[5];
        first_data = 6;
        if (length <= kLargest12BitLength) return malformed();
      } else if (length <= 7) {
        return malformed();
      }
      rx_state_ = RxState::idle;
      if (length > rx_.size()) {
        overflow_pending_ = true;
        ++counters_.errors;
        return IsoTpEvent::overflow;
      }
      rx_size_ = 8 - first_data;
      std::memcpy(rx_.data(), &frame.data[first_data], rx_size_);
      rx_expected_ = length;
      rx_sequence_ = 1;
      rx_state_ = RxState::receiving;
      rx_deadline_ms_ = now_ms + kIsoTpTimeout_ms;
      flow_control_pending_ = true;
      return IsoTpEvent::none;
    }
    case kConsecutive: {
      if (rx_state_ != RxState::receiving) return malformed();
      if ((frame.data[0] & 0x0F) != rx_sequence_) {
        rx_state_ = RxState::idle;
        ++counters_.errors;
        return IsoTpEvent::sequence_error;
      }
      const std::size_t n = std::min<std::size_t>(7, rx_expected_ - rx_size_);
      if (frame.dlc < n + 1) return malformed();
      std::memcpy(rx_.data() + rx_size_, &frame.data[1], n);
      rx_size_ += n;
      rx_sequence_ = static_cast<std::uint8_t>((rx_sequence_ + 1) & 0x0F);
      rx_deadline_ms_ = now_ms + kIsoTpTimeout_ms;
      if (rx_size_ < rx_expected_) return IsoTpEvent::none;
      rx_state_ = RxState::idle;
      ++counters_.packets_received;
      return IsoTpEvent::packet_ready;
    }
    case kFlowControl: return receive_flow_control(frame, now_ms);
    default: return malformed();
  }
}

IsoTpEvent IsoTpChannel::receive_flow_control(const CanFrame& frame, std::uint32_t now_ms) {
  if (tx_state_ != TxState::awaiting_flow_control || frame.dlc < 3) return IsoTpEvent::none;
  switch (frame.data[0] & 0x0F) {
    case kContinue:
      block_size_ = frame.data[1];
      block_left_ = block_size_;
      separation_ms_ = separation_ms(frame.data[2]);
      tx_state_ = TxState::consecutive;
      next_allowed_ms_ = now_ms;
      return IsoTpEvent::none;
    case kWait: tx_deadline_ms_ = now_ms + kIsoTpTimeout_ms; return IsoTpEvent::none;
    case kOverflow:
      tx_state_ = TxState::idle;
      ++counters_.errors;
      return IsoTpEvent::send_refused;
    default: ++counters_.errors; return IsoTpEvent::unexpected_frame;
  }
}

bool IsoTpChannel::send(std::span<const std::uint8_t> packet) {
  if (tx_state_ != TxState::idle || packet.empty() || packet.size() > tx_.size()) return false;
  std::memcpy(tx_.data(), packet.data(), packet.size());
  tx_size_ = packet.size();
  tx_at_ = 0;
  tx_state_ = packet.size() <= 7 ? TxState::single_pending : TxState::first_pending;
  return true;
}

std::optional<CanFrame> IsoTpChannel::next_frame(std::uint32_t now_ms) {
  if (overflow_pending_ || flow_control_pending_) {
    CanFrame f = frame_with(3);
    f.data[0] = static_cast<std::uint8_t>(kFlowControl << 4 | (overflow_pending_ ? kOverflow : kContinue));
    pending_ = overflow_pending_ ? Pending::overflow : Pending::flow_control;
    return f;
  }
  switch (tx_state_) {
    case TxState::single_pending: {
      CanFrame f = frame_with(static_cast<std::uint8_t>(tx_size_ + 1));
      f.data[0] = static_cast<std::uint8_t>(tx_size_);
      std::memcpy(&f.data[1], tx_.data(), tx_size_);
      pending_ = Pending::data;
      pending_bytes_ = tx_size_;
      return f;
    }
    case TxState::first_pending: {
      CanFrame f = frame_with(8);
      std::size_t first_data = 2;
      if (tx_size_ <= kLargest12BitLength) {
        f.data[0] = static_cast<std::uint8_t>(kFirst << 4 | tx_size_ >> 8);
        f.data[1] = static_cast<std::uint8_t>(tx_size_);
      } else {
        f.data[0] = kFirst << 4;
        f.data[1] = 0;
        for (std::size_t k = 0; k < 4; ++k) f.data[2 + k] = static_cast<std::uint8_t>(tx_size_ >> (24 - 8 * k));
        first_data = 6;
      }
      pending_bytes_ = 8 - first_data;
      std::memcpy(&f.data[first_data], tx_.data(), pending_bytes_);
      pending_ = Pending::data;
      return f;
    }
    case TxState::consecutive: {
      if (after(next_allowed_ms_, now_ms)) return std::nullopt;
      pending_bytes_ = std::min<std::size_t>(7, tx_size_ - tx_at_);
      CanFrame f = frame_with(static_cast<std::uint8_t>(pending_bytes_ + 1));
      f.data[0] = static_cast<std::uint8_t>(kConsecutive << 4 | tx_sequence_);
      std::memcpy(&f.data[1], tx_.data() + tx_at_, pending_bytes_);
      pending_ = Pending::data;
      return f;
    }
    case TxState::idle:
    case TxState::awaiting_flow_control: break;
  }
  pending_ = Pending::nothing;
  return std::nullopt;
}

void IsoTpChannel::frame_sent(std::uint32_t now_ms) {
  const Pending sent = pending_;
  pending_ = Pending::nothing;
  if (sent == Pending::nothing) return;
  ++counters_.frames_sent;
  if (sent == Pending::overflow) {
    overflow_pending_ = false;
    return;
  }
  if (sent == Pending::flow_control) {
    flow_control_pending_ = false;
    return;
  }
  switch (tx_state_) {
    case TxState::single_pending:
      tx_state_ = TxState::idle;
      ++counters_.packets_sent;
      return;
    case TxState::first_pending:
      tx_at_ = pending_bytes_;
      tx_sequence_ = 1;
      tx_state_ = TxState::awaiting_flow_control;
      tx_deadline_ms_ = now_ms + kIsoTpTimeout_ms;
      return;
    case TxState::consecutive:
      tx_at_ += pending_bytes_;
      tx_sequence_ = static_cast<std::uint8_t>((tx_sequence_ + 1) & 0x0F);
      next_allowed_ms_ = now_ms + separation_ms_;
      if (tx_at_ == tx_size_) {
        tx_state_ = TxState::idle;
        ++counters_.packets_sent;
      } else if (block_size_ != 0 && --block_left_ == 0) {
        tx_state_ = TxState::awaiting_flow_control;
        tx_deadline_ms_ = now_ms + kIsoTpTimeout_ms;
      }
      return;
    case TxState::idle:
    case TxState::awaiting_flow_control: return;
  }
}

IsoTpEvent IsoTpChannel::poll(std::uint32_t now_ms) {
  if (rx_state_ == RxState::receiving && after(now_ms, rx_deadline_ms_)) {
    rx_state_ = RxState::idle;
    ++counters_.errors;
    return IsoTpEvent::receive_timeout;
  }
  if (tx_state_ == TxState::awaiting_flow_control && after(now_ms, tx_deadline_ms_)) {
    tx_state_ = TxState::idle;
    ++counters_.errors;
    return IsoTpEvent::send_timeout;
  }
  return IsoTpEvent::none;
}

}  // namespace turner::wire

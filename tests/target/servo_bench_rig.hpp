// One arm's Dynamixel driver wired to emulated servos through two byte queues, with no heap
// and no OS: the same rig for the cross-target vectors and the on-target benchmark.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "turner/hal/dynamixel/arm_servos.hpp"
#include "turner/hal/dynamixel/emulated_servos.hpp"

namespace turner::testing {

class ByteQueue {
 public:
  std::size_t read(std::span<std::uint8_t> in) {
    std::size_t n = 0;
    while (n < in.size() && head_ != tail_) {
      in[n++] = bytes_[head_];
      head_ = (head_ + 1) % bytes_.size();
    }
    return n;
  }
  std::size_t write(std::span<const std::uint8_t> out) {
    std::size_t n = 0;
    while (n < out.size() && (tail_ + 1) % bytes_.size() != head_) {
      bytes_[tail_] = out[n++];
      tail_ = (tail_ + 1) % bytes_.size();
    }
    return n;
  }

 private:
  std::array<std::uint8_t, 1024> bytes_{};
  std::size_t head_ = 0, tail_ = 0;
};

// The driver's port: it reads what the servos sent and writes what they will receive.
struct DriverPort {
  ByteQueue& from_servos;
  ByteQueue& to_servos;
  std::size_t read(std::span<std::uint8_t> in) { return from_servos.read(in); }
  std::size_t write(std::span<const std::uint8_t> out) { return to_servos.write(out); }
};

struct ServoBenchRig {
  explicit ServoBenchRig(const hal::dynamixel::ArmServoConfig& config)
      : servos(config), port{from_servos, to_servos}, arm(port, config, 1) {}

  // The servos take what the driver sent and their replies go back.
  void exchange() {
    std::uint8_t chunk[128];
    for (std::size_t n; (n = to_servos.read(chunk)) > 0;) servos.receive(std::span<const std::uint8_t>(chunk, n));
    from_servos.write(servos.outbox());
    servos.clear_outbox();
  }
  bool set_up() {
    for (std::uint32_t k = 0; k < 1000; ++k) {
      const hal::dynamixel::SetupState s = arm.setup(k);
      if (s != hal::dynamixel::SetupState::in_progress) return s == hal::dynamixel::SetupState::done;
      exchange();
    }
    return false;
  }

  ByteQueue from_servos, to_servos;
  hal::dynamixel::EmulatedServos servos;
  DriverPort port;
  hal::dynamixel::ArmServos<DriverPort> arm;
};

}  // namespace turner::testing

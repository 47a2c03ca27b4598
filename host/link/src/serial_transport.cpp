#include "turner/link/serial_transport.hpp"

#include <poll.h>
#include <sys/ioctl.h>

#include <libserial/SerialPort.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "turner/hal/sil/serial_port_link.hpp"
#include "turner/wire/messages.hpp"

namespace turner::link {
namespace {

LibSerial::BaudRate baud_rate(int baud) {
  // The host's serial rates: what libserial names, from 9600 up.
  const std::optional<LibSerial::BaudRate> rate = hal::sil::libserial_baud_rate(baud);
  if (!rate) {
    throw std::invalid_argument("baud rate " + std::to_string(baud) +
                                " is not supported: use 115200, 230400, 460800, 921600, 1000000, 2000000, 3000000 "
                                "or 4000000 (500 Hz telemetry needs at least 460800)");
  }
  return *rate;
}

}  // namespace

SerialTransport::SerialTransport(const std::string& path, int baud)
    : path_(path),
      baud_(baud),
      port_(std::make_unique<LibSerial::SerialPort>()),
      frame_buffer_(wire::kMaxSerialFrameBytes),
      decoder_(frame_buffer_) {
  if (const auto problem = hal::sil::open_raw_serial_port(
          port_, path, baud_rate(baud),
          "give the device's tty, e.g. /dev/ttyUSB0, or the pseudo-terminal that turner-device printed (QEMU prints "
          "'char device redirected to ...')"))
    throw std::runtime_error(*problem);
}

SerialTransport::~SerialTransport() { hal::sil::close_serial_port(port_); }

std::string SerialTransport::name() const { return "serial " + path_ + " at " + std::to_string(baud_) + " baud"; }

void SerialTransport::send(std::span<const std::uint8_t> packet) {
  std::vector<std::uint8_t> frame(wire::serial_frame_max_bytes(packet.size()));
  const auto n = wire::encode_serial_frame(packet, frame);
  if (!n) throw std::logic_error("packet too large for a serial frame");
  frame.resize(*n);
  try {
    port_->Write(frame);
    port_->DrainWriteBuffer();
  } catch (const std::exception& e) {
    throw std::runtime_error("writing to " + path_ + " failed: " + e.what() + " (was the device stopped?)");
  }
  counters_.packet_bytes_out += packet.size();
  counters_.wire_bytes_out += frame.size();
}

void SerialTransport::take(std::span<const std::uint8_t> bytes) {
  counters_.wire_bytes_in += bytes.size();
  for (const std::uint8_t b : bytes) {
    const auto r = decoder_.push(b);
    if (r.error != wire::FrameError::none) ++counters_.bad_frames_in;
    if (r.packet.size() < 2) continue;
    const std::span<const std::uint8_t> message = r.packet.subspan(1);
    if (wire::message_type(message) == wire::MessageType::telemetry) {
      if (const auto s = wire::decode_telemetry(message)) deliver(*s);
    } else {
      replies_.emplace_back(r.packet.begin(), r.packet.end());
    }
  }
}

std::optional<std::vector<std::uint8_t>> SerialTransport::receive(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  LibSerial::DataBuffer chunk;
  for (;;) {
    if (!replies_.empty()) {
      std::vector<std::uint8_t> p = std::move(replies_.front());
      replies_.pop_front();
      return p;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) return std::nullopt;
    pollfd p{port_->GetFileDescriptor(), POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()) + 1);
    if (ready < 0 && errno != EINTR)
      throw std::runtime_error("waiting on " + path_ + " failed: " + std::strerror(errno));
    if (ready <= 0) continue;
    if ((p.revents & (POLLHUP | POLLERR)) != 0 && (p.revents & POLLIN) == 0) {
      throw std::runtime_error("the device at " + path_ + " went away (its end of the link was closed)");
    }
    int available = 0;
    ioctl(p.fd, FIONREAD, &available);
    if (available <= 0) continue;
    chunk.clear();
    port_->Read(chunk, static_cast<std::size_t>(available), 100);
    take(chunk);
  }
}

}  // namespace turner::link

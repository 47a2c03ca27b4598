#include "turner/hal/sil/serial_port_link.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <libserial/SerialPort.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "turner/hal/byte_link.hpp"

namespace turner::hal::sil {
namespace {

// The rates a Dynamixel bus runs at that libserial names.
constexpr std::uint32_t kDynamixelRates[] = {57600, 115200, 1000000, 2000000, 3000000, 4000000};

LibSerial::BaudRate baud_rate(std::uint32_t baud) {
  const bool dynamixel =
      std::find(std::begin(kDynamixelRates), std::end(kDynamixelRates), baud) != std::end(kDynamixelRates);
  const std::optional<LibSerial::BaudRate> rate = libserial_baud_rate(baud);
  if (!dynamixel || !rate) {
    throw std::invalid_argument("baud rate " + std::to_string(baud) +
                                " is not one a Dynamixel bus runs at here: use 57600, 115200, 1000000, 2000000, "
                                "3000000 (the CRANE-X7's) or 4000000");
  }
  return *rate;
}

}  // namespace

std::optional<LibSerial::BaudRate> libserial_baud_rate(std::int64_t baud) {
  using B = LibSerial::BaudRate;
  switch (baud) {
    case 9600: return B::BAUD_9600;
    case 19200: return B::BAUD_19200;
    case 38400: return B::BAUD_38400;
    case 57600: return B::BAUD_57600;
    case 115200: return B::BAUD_115200;
    case 230400: return B::BAUD_230400;
    case 460800: return B::BAUD_460800;
    case 921600: return B::BAUD_921600;
    case 1000000: return B::BAUD_1000000;
    case 2000000: return B::BAUD_2000000;
    case 3000000: return B::BAUD_3000000;
    case 4000000: return B::BAUD_4000000;
    default: return std::nullopt;
  }
}

void open_raw_serial_port(LibSerial::SerialPort& port, const std::string& path, LibSerial::BaudRate rate,
                          const std::string& missing_hint) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("no serial device at " + path + ": " + missing_hint);
  try {
    port.Open(path);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot open serial device " + path + ": " + e.what() +
                             " (check permissions: the dialout group)");
  }
  const int fd = port.GetFileDescriptor();
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    port.Close();
    throw std::runtime_error("serial device " + path +
                             " is busy: another program holds it (another turner command?); stop it and retry");
  }
  if (!isatty(fd)) {
    port.Close();
    throw std::runtime_error(path + " is not a serial port (not a terminal device): check the path");
  }
  port.SetBaudRate(rate);
  port.SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
  port.SetParity(LibSerial::Parity::PARITY_NONE);
  port.SetStopBits(LibSerial::StopBits::STOP_BITS_1);
  port.SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
  // The traffic is binary: no echo, no line discipline, no CR/LF translation.
  termios t{};
  tcgetattr(fd, &t);
  cfmakeraw(&t);
  tcsetattr(fd, TCSANOW, &t);
  port.FlushIOBuffers();
}

SerialPortLink::SerialPortLink(const std::string& path, std::uint32_t baud)
    : path_(path), port_(std::make_unique<LibSerial::SerialPort>()) {
  const LibSerial::BaudRate rate = baud_rate(baud);
  open_raw_serial_port(*port_, path, rate, "check the adapter is plugged in and the path");
  fd_ = port_->GetFileDescriptor();
  // Low latency where the driver has it (USB serial); a pseudo-terminal refuses, harmlessly.
  serial_struct ss{};
  if (ioctl(fd_, TIOCGSERIAL, &ss) == 0) {
    ss.flags |= ASYNC_LOW_LATENCY;
    ioctl(fd_, TIOCSSERIAL, &ss);
  }
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

SerialPortLink::~SerialPortLink() {
  if (port_->IsOpen()) port_->Close();
}

std::size_t SerialPortLink::read(std::span<std::uint8_t> in) {
  const ssize_t n = ::read(fd_, in.data(), in.size());
  if (n <= 0) return 0;
  bytes_read_ += static_cast<std::uint64_t>(n);
  return static_cast<std::size_t>(n);
}

std::size_t SerialPortLink::write(std::span<const std::uint8_t> out) {
  const ssize_t n = ::write(fd_, out.data(), out.size());
  if (n <= 0) return 0;
  bytes_written_ += static_cast<std::uint64_t>(n);
  return static_cast<std::size_t>(n);
}

static_assert(ByteLink<SerialPortLink>);

}  // namespace turner::hal::sil

#include "turner/hal/sil/serial_port_link.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <libserial/SerialPort.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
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

std::string busy(const std::string& path) {
  return "serial device " + path + " is busy: another program holds it (another turner command?); stop it and retry";
}

std::string cannot_open(const std::string& path, int error, const std::string& where) {
  switch (error) {
    case ENOENT:
    case ENOTDIR:
    case ENXIO:
    case ENODEV: return "no serial device at " + path + " (" + std::strerror(error) + "): " + where;
    case EACCES:
    case EPERM:
      return "no permission to open serial device " + path +
             ": join its group (sudo usermod -aG dialout $USER, then log in again) or use another port";
    case EBUSY: return busy(path);
    default: return "cannot open serial device " + path + ": " + std::strerror(error) + ": " + where;
  }
}

std::string not_a_serial_port(const std::string& path, const struct stat& st, const std::string& where) {
  const char* kind = S_ISDIR(st.st_mode)    ? "a directory"
                     : S_ISREG(st.st_mode)  ? "a regular file"
                     : S_ISFIFO(st.st_mode) ? "a FIFO"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                                            : "a character device";
  return path + " is " + kind + ", not a serial port (a terminal device): " + where;
}

// libserial's part of the opening, on a path known to be a terminal; its exceptions become
// the message.
std::optional<std::string> open_with_libserial(LibSerial::SerialPort& port, const std::string& path,
                                               LibSerial::BaudRate rate, const std::string& where) {
  try {
    port.Open(path);
  } catch (const std::exception& e) {
    return "cannot open serial device " + path + ": " + e.what() + ": " + where;
  }
  const int fd = port.GetFileDescriptor();
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) return busy(path);
  try {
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
  } catch (const std::exception& e) {
    return "cannot set serial device " + path + " to raw 8N1: " + e.what() + ": check the device and retry";
  }
  return std::nullopt;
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

std::optional<std::string> open_raw_serial_port(std::unique_ptr<LibSerial::SerialPort>& port, const std::string& path,
                                                LibSerial::BaudRate rate, const std::string& where) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return cannot_open(path, errno, where);
  if (!S_ISCHR(st.st_mode)) return not_a_serial_port(path, st, where);
  // Held until libserial has its own descriptor, so that the other end of a pseudo-terminal
  // sees no hang-up in between.
  const int probe = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (probe < 0) return cannot_open(path, errno, where);
  if (isatty(probe) == 0) {
    ::close(probe);
    return not_a_serial_port(path, st, where);
  }
  const std::optional<std::string> problem = open_with_libserial(*port, path, rate, where);
  ::close(probe);
  if (problem) close_serial_port(port);
  return problem;
}

void close_serial_port(std::unique_ptr<LibSerial::SerialPort>& port) noexcept {
  if (!port) return;
  try {
    if (port->IsOpen()) port->Close();
    return;
  } catch (const std::exception&) {
  }
  // A port libserial could not close stays open to it, and its destructor would throw: the
  // descriptor is closed here and the object is let go.
  try {
    ::close(port->GetFileDescriptor());
  } catch (const std::exception&) {
  }
  static_cast<void>(port.release());
}

SerialPortLink::SerialPortLink(const std::string& path, std::uint32_t baud)
    : path_(path), port_(std::make_unique<LibSerial::SerialPort>()) {
  const LibSerial::BaudRate rate = baud_rate(baud);
  if (const auto problem = open_raw_serial_port(port_, path, rate,
                                                "give the arm's serial adapter, e.g. /dev/ttyUSB0 (is it plugged in?), "
                                                "or a pseudo-terminal that 'turner servo-emulator' printed"))
    throw std::runtime_error(*problem);
  fd_ = port_->GetFileDescriptor();
  // Low latency where the driver has it (USB serial); a pseudo-terminal refuses, harmlessly.
  serial_struct ss{};
  if (ioctl(fd_, TIOCGSERIAL, &ss) == 0) {
    ss.flags |= ASYNC_LOW_LATENCY;
    ioctl(fd_, TIOCSSERIAL, &ss);
  }
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

SerialPortLink::~SerialPortLink() { close_serial_port(port_); }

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

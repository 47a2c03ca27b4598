// A serial port on the host as a ByteLink: a USB serial adapter (the U2D2 of a Dynamixel
// bus, /dev/ttyUSB0) or a pseudo-terminal, opened through libserial, raw 8N1 at the given
// baud rate, with reads and writes that never block.
//
// On a USB adapter the driver's latency timer decides how soon replies arrive (16 ms by
// default on FTDI chips, far beyond a 2 ms period): the constructor asks for low latency,
// and the message of a late servo says to set the timer to 1 ms.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include <termios.h>

namespace LibSerial {
class SerialPort;
enum class BaudRate : speed_t;
}  // namespace LibSerial

namespace turner::hal::sil {

// libserial's name for a baud rate; nothing for rates it has no name for.
std::optional<LibSerial::BaudRate> libserial_baud_rate(std::int64_t baud);

// Opens a serial device for binary traffic, as every serial user here does: it must exist, be
// a terminal (libserial is never handed anything else: its destructor throws on a port whose
// settings it could not read), and not be held by another program (an advisory lock, so a
// second tool is refused instead of stealing half of each reply); then raw 8N1 without flow
// control at the given rate, buffers flushed. `port` is a closed port, open afterwards.
// Returns why it could not be opened instead: one line naming the path, what is wrong and
// what to do (`where` says where the right path is found); the port is closed again then.
[[nodiscard]] std::optional<std::string> open_raw_serial_port(std::unique_ptr<LibSerial::SerialPort>& port,
                                                              const std::string& path, LibSerial::BaudRate rate,
                                                              const std::string& where);

// Closes the port without throwing, whatever state it is in (libserial throws from Close and
// from its destructor when it cannot restore a port's settings, e.g. after a hang-up).
void close_serial_port(std::unique_ptr<LibSerial::SerialPort>& port) noexcept;

class SerialPortLink {
 public:
  // Throws std::runtime_error, one line naming the path, what is wrong and what to do.
  SerialPortLink(const std::string& path, std::uint32_t baud);
  ~SerialPortLink();
  SerialPortLink(const SerialPortLink&) = delete;
  SerialPortLink& operator=(const SerialPortLink&) = delete;

  std::size_t read(std::span<std::uint8_t> in);
  std::size_t write(std::span<const std::uint8_t> out);

  [[nodiscard]] int fd() const { return fd_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::uint64_t bytes_read() const { return bytes_read_; }
  [[nodiscard]] std::uint64_t bytes_written() const { return bytes_written_; }

 private:
  std::string path_;
  std::unique_ptr<LibSerial::SerialPort> port_;
  int fd_ = -1;
  std::uint64_t bytes_read_ = 0;
  std::uint64_t bytes_written_ = 0;
};

}  // namespace turner::hal::sil

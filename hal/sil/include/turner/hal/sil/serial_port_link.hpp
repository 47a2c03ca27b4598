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
#include <span>
#include <string>

namespace LibSerial {
class SerialPort;
}

namespace turner::hal::sil {

class SerialPortLink {
 public:
  // Throws std::runtime_error naming the path and what to check.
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

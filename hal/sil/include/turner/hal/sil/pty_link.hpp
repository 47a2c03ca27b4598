// The SIL device's serial link: a pseudo-terminal whose slave end the host opens like a
// serial port (its path is printed at start). A ByteLink: non-blocking reads and writes on
// the master end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace turner::hal::sil {

class PtyLink {
 public:
  // Throws std::runtime_error naming the call that failed.
  PtyLink();
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] int fd() const { return master_; }

  std::size_t read(std::span<std::uint8_t> in);
  std::size_t write(std::span<const std::uint8_t> out);

 private:
  int master_ = -1;
  // Held open so that the master never reads end-of-file while no host is attached.
  int slave_ = -1;
  std::string path_;
};

}  // namespace turner::hal::sil

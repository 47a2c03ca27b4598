#include "turner/hal/sil/pty_link.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "turner/hal/byte_link.hpp"

namespace turner::hal::sil {
namespace {

[[noreturn]] void fail(const char* call) {
  throw std::runtime_error(std::string("pseudo-terminal: ") + call + " failed: " + std::strerror(errno));
}

}  // namespace

PtyLink::PtyLink() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (master_ < 0) fail("posix_openpt");
  if (grantpt(master_) != 0) fail("grantpt");
  if (unlockpt(master_) != 0) fail("unlockpt");
  const char* name = ptsname(master_);
  if (name == nullptr) fail("ptsname");
  path_ = name;
  slave_ = open(name, O_RDWR | O_NOCTTY);
  if (slave_ < 0) fail("open of the slave end");
  // Raw bytes both ways until the host sets its own mode: no echo, no line editing, no
  // translation of the zero delimiters or of CR/LF.
  termios t{};
  if (tcgetattr(slave_, &t) != 0) fail("tcgetattr");
  cfmakeraw(&t);
  if (tcsetattr(slave_, TCSANOW, &t) != 0) fail("tcsetattr");
}

PtyLink::~PtyLink() {
  if (slave_ >= 0) close(slave_);
  if (master_ >= 0) close(master_);
}

std::size_t PtyLink::read(std::span<std::uint8_t> in) {
  const ssize_t n = ::read(master_, in.data(), in.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

std::size_t PtyLink::write(std::span<const std::uint8_t> out) {
  const ssize_t n = ::write(master_, out.data(), out.size());
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

static_assert(ByteLink<PtyLink>);

}  // namespace turner::hal::sil

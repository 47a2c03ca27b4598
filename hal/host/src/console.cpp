#include "turner/hal/console.hpp"

#include <cstdio>

namespace turner::hal {

void console_write(std::span<const char> text) {
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
}

}  // namespace turner::hal

#include "turner/hal/cortex_m/semihosting.hpp"

#include <cstdint>

namespace turner::hal::cortex_m {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysExit = 0x18;
constexpr std::uintptr_t kStoppedApplicationExit = 0x20026;
constexpr std::uintptr_t kStoppedInternalError = 0x20024;

int semihost_call(int operation, const void* argument) {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihost_write(std::span<const char> text) {
  // SYS_WRITE0 takes a NUL-terminated string, so the text goes out in terminated chunks.
  char chunk[128];
  std::size_t at = 0;
  for (const char c : text) {
    chunk[at++] = c;
    if (at == sizeof(chunk) - 1) {
      chunk[at] = '\0';
      semihost_call(kSysWrite0, chunk);
      at = 0;
    }
  }
  chunk[at] = '\0';
  if (at != 0) semihost_call(kSysWrite0, chunk);
}

void semihost_exit(bool success) {
  // On 32-bit ARM the stop reason is passed in r1 itself, not through a parameter block.
  semihost_call(kSysExit, reinterpret_cast<const void*>(success ? kStoppedApplicationExit : kStoppedInternalError));
  for (;;) {
  }
}

}  // namespace turner::hal::cortex_m

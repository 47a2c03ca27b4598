// Refuses to start on a CPU below the instruction-set level the host build was compiled for
// (TURNER_HOST_MARCH, cmake/TurnerFlags.cmake), with a line that says so, instead of dying
// of an illegal instruction somewhere later. Compiled for the x86-64 baseline so that the
// check itself runs anywhere, and before every other constructor of the program.
#include <cstdio>
#include <cstdlib>

namespace {

__attribute__((constructor(101))) void check_cpu_level() {
  __builtin_cpu_init();  // the detection's own constructor may not have run yet
  if (__builtin_cpu_supports(TURNER_HOST_MARCH)) return;
  std::fprintf(stderr,
               "turner: this build needs an %s CPU and this machine's CPU is below it: rebuild here with "
               "-DTURNER_HOST_ISA=x86-64-v2 (or -DTURNER_NATIVE=ON)\n",
               TURNER_HOST_MARCH);
  std::_Exit(2);
}

}  // namespace

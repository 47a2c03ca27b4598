// An image that allocates, linked without the image check: the check must refuse it (the
// ctest firmware_image_check_refuses_heap), which shows the check can fail.
#include <cstdlib>

extern "C" void* _sbrk(int) { return nullptr; }

int main() {
  void* volatile p = std::malloc(16);
  std::free(p);
  return 0;
}

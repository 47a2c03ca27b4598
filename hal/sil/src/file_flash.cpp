#include "turner/hal/sil/file_flash.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace turner::hal::sil {

std::span<std::uint8_t> FileFlash::map(const std::string& path, std::size_t bytes) {
  if (path.empty()) {
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::runtime_error(std::string("cannot map flash memory: ") + std::strerror(errno));
    std::memset(p, 0xFF, bytes);
    return {static_cast<std::uint8_t*>(p), bytes};
  }
  const int fd = open(path.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0) throw std::runtime_error("cannot open flash file " + path + ": " + std::strerror(errno));
  struct stat st {};
  fstat(fd, &st);
  const bool fresh = st.st_size == 0;
  if (!fresh && static_cast<std::size_t>(st.st_size) != bytes) {
    close(fd);
    throw std::runtime_error("flash file " + path + " is " + std::to_string(st.st_size) + " bytes, not " +
                             std::to_string(bytes) + ": it belongs to another build; remove it");
  }
  if (fresh && ftruncate(fd, static_cast<off_t>(bytes)) != 0) {
    close(fd);
    throw std::runtime_error("cannot size flash file " + path + ": " + std::strerror(errno));
  }
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (p == MAP_FAILED) throw std::runtime_error("cannot map flash file " + path + ": " + std::strerror(errno));
  const std::span<std::uint8_t> memory(static_cast<std::uint8_t*>(p), bytes);
  if (fresh) std::memset(memory.data(), 0xFF, bytes);
  return memory;
}

FileFlash::FileFlash(const std::string& path, std::size_t bytes, std::size_t sector_bytes)
    : memory_(map(path, bytes)), flash_(memory_, sector_bytes) {}

FileFlash::~FileFlash() { munmap(memory_.data(), memory_.size()); }

static_assert(NvStorage<FileFlash>);

}  // namespace turner::hal::sil
